#include "model/state.hpp"

#include <stdexcept>

namespace gr {

std::string to_string(TangentialVelocity t) { return t == TangentialVelocity::surface ? "surface" : "centre"; }

TangentialVelocity tangential_from_string(const std::string& s) {
  if (s == "surface") return TangentialVelocity::surface;
  if (s == "centre" || s == "center") return TangentialVelocity::centre;
  throw std::invalid_argument("tangential velocity must be 'surface' or 'centre', got '" + s + "'");
}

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
