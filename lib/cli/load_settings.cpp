#include "cli/load_settings.hpp"

#include "base/error.hpp"
#include "cli/state_tool.hpp"
#include "cli/tool.hpp"

namespace gr {

LoadToolSettings load_settings(const Args& args) {
  LoadToolSettings s;
  LoadSettings& ls = s.load;
  ls.p = args.real("pressure");
  ls.increments = args.integer("increments");
  ls.gravity = args.text("gravity") == "on";
  if (ls.p == 0 && !ls.gravity)
    throw usage_error("--pressure", "p = 0 with gravity off leaves nothing to hold the packing together: "
                                    "give p > 0 or --gravity on");
  ls.piston_mass = args.real("piston-mass");
  ls.relax.ftol = args.real("ftol");
  ls.law = friction_choice(args);
  s.input = args.input();
  s.progress = progress_mode(args);
  return s;
}

}  // namespace gr
