#include "cli/load_settings.hpp"

#include "cli/state_tool.hpp"
#include "cli/tool.hpp"

namespace gr {

LoadToolSettings load_settings(const Args& args) {
  LoadToolSettings s;
  LoadSettings& ls = s.load;
  ls.p = args.real("pressure");
  ls.increments = args.integer("increments");
  ls.gravity = args.text("gravity") == "on";  // on when p = 0, by the table
  ls.piston_mass = args.real("piston-mass");
  ls.relax.ftol = args.real("ftol");
  ls.law = friction_choice(args);
  s.input = args.input();
  s.progress = progress_mode(args);
  return s;
}

}  // namespace gr
