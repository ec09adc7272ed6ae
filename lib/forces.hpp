// All forces on the grains at one instant: grain-grain contacts, image-grain
// walls (DESIGN.md 1), gravity, and an optional background drag used only
// while preparing packings. Also the force the grains exert on each wall.
#pragma once
#include <vector>

#include "contact_law.hpp"
#include "neighbours.hpp"
#include "state.hpp"

namespace gr {

struct ForceConfig {
  ContactLaw law{10.0, 0.1, 0.1};
  bool surface_velocity = true;
  double gravity_x = 0.0, gravity_y = 0.0;
  double drag = 0.0;       // background drag rate: force -drag * m * v (preparation only)
  bool left_wall = true;   // false while the packing is poured (DESIGN.md 2, step 1)

  // The model stored in the state, walls closed, no drag.
  static ForceConfig of(const State& s);
  // The same without any velocity-dependent force, for minimisers and energies.
  ForceConfig conservative() const;
};

struct WallForce {
  double x = 0.0, y = 0.0;
};

struct Forces {
  std::vector<double> fx, fy, torque;
  WallForce on_left, on_right, on_bottom, on_top;  // force by the grains on each wall
  double elastic_sum = 0.0;  // sum of g delta^1.5 over grain-grain contacts
  long contacts = 0;         // grain-grain contacts
  double max_overlap = 0.0;  // largest overlap of a pair or grain-image pair
  double elastic_energy = 0.0;

  double mean_contact_force() const { return contacts ? elastic_sum / static_cast<double>(contacts) : 0.0; }
};

class ForceField {
 public:
  ForceField(const State& s, const ForceConfig& config);
  void compute(const State& s, const Neighbours& nl, Forces& out) const;
  const ForceConfig& config() const { return config_; }

 private:
  ForceConfig config_;
  std::vector<double> radius_;
};

}  // namespace gr
