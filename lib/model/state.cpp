#include "model/state.hpp"

namespace gr {

void State::add_grain(double px, double py, double d) {
  x.push_back(px);
  y.push_back(py);
  vx.push_back(0.0);
  vy.push_back(0.0);
  angle.push_back(0.0);
  spin.push_back(0.0);
  diameter.push_back(d);
  mass.push_back(grain_mass(d));
  inertia.push_back(grain_inertia(d));
}

}  // namespace gr
