// What a picture of a packing at one instant shows, per grain: position,
// velocity, grain-grain contacts and the force its contacts carry; and the
// piston. The frames of a trajectory (lib/io/trajectory) and of gr-export.
#pragma once
#include <vector>

#include "engine/forces.hpp"
#include "engine/neighbours.hpp"
#include "model/state.hpp"

namespace gr {

struct Frame {
  double time = 0.0;
  double omega = 0.0;  // the drive frequency; 0 for a state at rest
  double piston_x = 0.0, piston_y = 0.0, piston_vx = 0.0, piston_vy = 0.0;
  std::vector<double> x, y, vx, vy;
  // Contacts with other grains (the Z of <Z_c>), and the sum of the
  // magnitudes of the contact forces on the grain, walls included: where the
  // force chains run.
  std::vector<double> contacts, force;
};

// The frame of s from the force evaluation f made on its neighbour list nl
// (the integrator's last step, or one of its own).
Frame frame_of(const State& s, const Forces& f, const Neighbours& nl, double omega);
// The frame of s with one force evaluation of its own model.
Frame frame_of(const State& s);

}  // namespace gr
