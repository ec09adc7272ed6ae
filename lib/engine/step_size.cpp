#include "engine/step_size.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "engine/forces.hpp"
#include "engine/neighbours.hpp"

namespace gr {

double contact_period(const State& s, double min_overlap) {
  Neighbours nl(0.0);
  nl.build(s, true);
  Forces f;
  ForceField(s, ForceConfig::of(s).conservative()).compute(s, nl, f);
  // The floor keeps the step finite for a state with no contact at all.
  const double delta = std::max({f.max_overlap(), min_overlap, 1e-6});
  const double m_small = *std::min_element(s.mass.begin(), s.mass.end());
  const double stiffness = std::visit([&](const auto& law) { return law.step_stiffness(delta); }, s.model.law);
  return 2.0 * M_PI * std::sqrt(0.5 * m_small / stiffness);
}

double stable_dt(const State& s, double min_overlap) { return contact_period(s, min_overlap) / 40.0; }

double drive_dt(const State& s) { return contact_period(s, 0.0) / drive_steps_per_period; }

}  // namespace gr
