#include "cli/pack_settings.hpp"

#include <cstdio>

#include "base/error.hpp"
#include "cli/state_tool.hpp"
#include "cli/tool.hpp"

namespace gr {

namespace {

ImportBox parse_box(const std::string& text) {
  ImportBox b;
  b.given = true;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &b.left, &b.right, &b.bottom, &b.top, &tail) != 4 ||
      !(b.right > b.left && b.top > b.bottom))
    throw usage_error("--box", "expected L,R,B,T with L < R and B < T, got '" + text + "'");
  return b;
}

}  // namespace

PackRunSettings pack_settings(const Args& args) {
  PackRunSettings s;
  PackSettings& ps = s.pour;
  ps.model = model_from(args);
  try {
    ps.model.law = chosen_law(friction_choice(args), ps.model.law);
  } catch (const LawChoiceError& e) {
    throw law_choice_usage(e);
  }
  if (args.has("import")) {
    s.import = args.text("import");
    if (args.has("box")) s.box = parse_box(args.text("box"));
  }  // pouring has a positive gravity by the table
  // The options an import excludes keep their defaults, unused.
  ps.n = args.integer("grains");
  ps.size_ratio = args.real("ratio");
  ps.large_fraction = args.real("large-fraction");
  ps.seed = static_cast<unsigned long>(args.integer("seed"));
  ps.aspect = args.real("aspect");
  ps.gravity = args.real("gravity");
  ps.gas_speed = args.real("gas-speed");
  ps.piston_mass = args.real("piston-mass");
  ps.relax.ftol = args.real("ftol");
  s.progress = progress_mode(args);
  return s;
}

}  // namespace gr
