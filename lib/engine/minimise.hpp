// FIRE (Bitzek et al., PRL 97, 170201, 2006): brings a packing to rest under
// its conservative forces (contacts, gravity, the static load on a free
// piston). Used only in preparation and loading (doc/design.md 2).
#pragma once
#include <algorithm>
#include <string>

#include "engine/block_schedule.hpp"
#include "engine/forces.hpp"
#include "model/state.hpp"

namespace gr {

struct RelaxSettings {
  // At rest when every grain's net force (and, under a law with tangential
  // forces, its torque over its radius) is below ftol times the force scale
  // (RelaxResult::force_scale: the mean grain-grain contact force, or with no
  // grain-grain contact the mean wall contact force), and the piston's below
  // ftol times the larger of the load and that scale.
  double ftol = 1e-4;
  long max_iterations = 2000000;
  // Where the iterations run (threads from parallel_min grains): no number
  // depends on it.
  ThreadSettings threads;

  double grain_limit(double force_scale) const { return ftol * force_scale; }
  double piston_limit(double load, double force_scale) const { return ftol * std::max(load, force_scale); }
};

struct RelaxResult {
  long iterations = 0;
  double max_residual = 0.0;      // largest net force on a grain
  double piston_residual = 0.0;   // net force on the piston
  double mean_contact_force = 0.0;
  // The force the residuals are measured against: the mean grain-grain
  // contact force, or, where no two grains touch (a single grain between
  // the walls), the mean force of the wall contacts; 0 with no contact.
  double force_scale = 0.0;
  bool converged = false;

  // For the error of a relaxation that did not converge: "did not come to
  // rest in N FIRE iterations (...)", with the residuals against their targets.
  std::string not_at_rest(const RelaxSettings& settings, double load) const;
};

// Relaxes s in place with the forces of config (its damping is ignored);
// load is the total downward force on the piston, which moves only when
// piston_free. Velocities and spins are zero on return. A law with a
// contact history turns the grains too, and its history advances once an
// iteration.
RelaxResult relax(State& s, const ForceConfig& config, double load, bool piston_free, const RelaxSettings& settings);

}  // namespace gr
