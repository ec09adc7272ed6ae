#include "cli/spectrum_settings.hpp"

#include "base/error.hpp"

namespace gr {

SpectrumSettings spectrum_settings(const Args& args) {
  SpectrumSettings s;
  const std::string& component = args.text("component");  // one of the table's choices
  s.component = component == "x" ? 0 : component == "y" ? 1 : -1;
  s.full = args.flag("full");
  s.harmonics = args.flag("harmonics");
  s.blocks = args.integer("blocks");
  if (s.blocks < 2) throw usage_error("--blocks", "must be at least 2, got " + std::to_string(s.blocks));
  s.inputs = args.inputs_or_stdin();
  s.output = args.text("output");
  s.quiet = args.flag("quiet");
  return s;
}

}  // namespace gr
