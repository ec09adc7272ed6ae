// The simulated system: grains (structure of arrays, for the hot loop), the
// box walls, the piston and the model parameters (doc/design.md 1 and 3).
#pragma once
#include <string>
#include <vector>

namespace gr {

// How the tangential damping sees the relative velocity (doc/design.md 1).
enum class TangentialVelocity {
  surface,  // of the two surfaces at the contact point, spins included (default)
  centre,   // of the two centres, the paper's literal reading
};
std::string to_string(TangentialVelocity t);
TangentialVelocity tangential_from_string(const std::string& s);  // throws std::invalid_argument

struct Model {
  double hertz_g = 10.0;
  double gamma_n = 0.1;
  double gamma_s = 0.1;
  double gravity_x = 0.0;  // acceleration; the force on grain i is m_i * gravity
  double gravity_y = 0.0;
  TangentialVelocity tangential = TangentialVelocity::surface;
};

struct Walls {
  double left = 0.0, right = 0.0, bottom = 0.0;
};

struct Piston {
  double y = 0.0, x = 0.0, vy = 0.0, vx = 0.0;
  double mass = 1.0;
  double static_load = 0.0;  // p, total force pressing the piston down
};

struct State {
  std::vector<double> x, y, vx, vy, angle, spin, diameter, mass, inertia;
  Walls walls;
  Piston piston;
  Model model;
  double time = 0.0;
  double dt = 0.0;
  std::vector<std::string> history;  // one line per tool invocation, oldest first

  size_t size() const { return x.size(); }
  // Appends a grain at rest with the mass and inertia of doc/design.md 1.
  void add_grain(double px, double py, double d);
};

inline double grain_mass(double d) { return d * d; }                 // areal density 4/pi
inline double grain_inertia(double d) { return d * d * d * d / 8.0; }  // uniform disk

}  // namespace gr
