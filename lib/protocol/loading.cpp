#include "protocol/loading.hpp"

#include <string>

#include "base/error.hpp"
#include "engine/forces.hpp"
#include "engine/instability.hpp"
#include "engine/step_size.hpp"

namespace gr {

LoadReport load(State& s, const LoadSettings& ls, Progress& progress) {
  if (ls.law.given) {
    s.model.law = chosen_law(ls.law, s.model.law);
    s.contacts = ContactHistory();  // every spring starts unstretched, as --friction says
  }
  if (!ls.gravity) s.model.gravity_x = s.model.gravity_y = 0.0;
  if (ls.piston_mass > 0) s.piston.mass = ls.piston_mass;
  // FIRE starts from the step of the stiffest contact expected.
  s.dt = stable_dt(s, 1e-3);
  const ForceConfig config = ForceConfig::of(s);
  LoadReport report;
  for (long k = 1; k <= ls.increments; ++k) {
    const double p = ls.p * static_cast<double>(k) / static_cast<double>(ls.increments);
    progress.update(static_cast<double>(k - 1) / static_cast<double>(ls.increments),
                    "load " + std::to_string(k) + "/" + std::to_string(ls.increments));
    s.piston.static_load = p;
    RelaxResult r = relax(s, config, p, true, ls.relax);
    report.iterations += r.iterations;
    if (!r.converged)
      throw simulation_error("increment " + std::to_string(k) + " (p = " + message_number(p) + "): the packing " +
                             r.not_at_rest(ls.relax, p));
    check_bounded(s, true);
  }
  s.piston.static_load = ls.p;
  s.dt = stable_dt(s, 0.0);
  progress.finish();
  return report;
}

}  // namespace gr
