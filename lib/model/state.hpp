// The simulated system: grains (structure of arrays, for the hot loop), the
// box walls, the piston and the model parameters (doc/design.md 1 and 3).
#pragma once
#include <string>
#include <vector>

#include "model/contact_history.hpp"
#include "model/contact_law.hpp"

namespace gr {

struct Model {
  ContactLaw law;  // the paper's unless chosen otherwise
  double gravity_x = 0.0;  // acceleration; the force on grain i is m_i * gravity
  double gravity_y = 0.0;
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
  ContactHistory contacts;  // what the law keeps of each contact; empty for the paper's law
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
