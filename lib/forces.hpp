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
  // Grains from which the per-step loops run on OpenMP threads: below it
  // forking and the barriers cost more than they save (bench/scaling, 2 threads
  // on this 2-core VM: 1.27x at 10^4 grains, 2.0x at 10^5). Same results either way.
  size_t parallel_min = 10000;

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
  long contacts = 0;  // grain-grain contacts
  // Force on grain i of each listed pair, its tangential component, and the
  // overlap (all 0 when apart).
  std::vector<double> pair_fx, pair_fy, pair_ft, pair_delta;
  std::vector<double> surface_speed;  // R w of each grain: scratch of the evaluation
  double wall_overlap = 0.0;  // largest grain-image overlap
  double hertz_g = 0.0;

  // Summaries the dynamics does not need, computed when asked.
  double max_overlap() const;  // of a pair or grain-image pair
  double mean_contact_force() const;  // mean g delta^1.5 over grain-grain contacts
};

class ForceField {
 public:
  ForceField(const State& s, const ForceConfig& config);
  void compute(const State& s, const Neighbours& nl, Forces& out) const;
  // Elastic energy of the contacts (not needed by the dynamics, so apart).
  double elastic_energy(const State& s, const Neighbours& nl) const;
  const ForceConfig& config() const { return config_; }

 private:
  ForceConfig config_;
  std::vector<double> radius_;
};

}  // namespace gr
