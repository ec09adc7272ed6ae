// Velocity Verlet for the grains (translation and spin) and the piston.
// Velocity-dependent forces (the contact damping, the preparation's drag) are
// evaluated with the predicted velocity at the end of the step, v(t) +
// dt F(t) / m, which is off by O(dt^2): the modified velocity Verlet of Groot
// and Warren (J. Chem. Phys. 107, 4423 (1997)) with lambda = 1. With the
// half-step velocity instead (lambda = 1/2, LAMMPS' fix nve/sphere) the
// damping lags by dt/2 and the scheme is only first order in dt. Without
// velocity-dependent forces it is velocity Verlet, symplectic.
#pragma once
#include <cmath>
#include <vector>

#include "engine/block_schedule.hpp"
#include "engine/forces.hpp"
#include "engine/neighbours.hpp"
#include "model/state.hpp"

namespace gr {

// The load on the piston (doc/design.md 1): -p y_hat + F sin(omega (t - t0)) alpha_hat,
// F the force amplitude, t0 the start of the drive.
struct PistonLoad {
  double p = 0.0;
  double amplitude = 0.0;
  double omega = 0.0;
  double t0 = 0.0;
  bool shear = false;  // alpha = x when true, y otherwise

  double drive(double t) const { return amplitude * std::sin(omega * (t - t0)); }
  double fx(double t) const { return shear ? drive(t) : 0.0; }
  double fy(double t) const { return -p + (shear ? 0.0 : drive(t)); }
};

// Which piston coordinates move; a held coordinate keeps its velocity at 0.
struct PistonFreedom {
  bool y = false;
  bool x = false;
};

// Velocity Verlet; its steps run on the threads as its BlockSchedule says.
class Integrator : private StepStages {
 public:
  Integrator(State& s, const ForceConfig& config, const PistonLoad& load, PistonFreedom freedom,
             double skin = default_skin, ThreadSettings threads = {});
  void step();
  void run(long steps) {
    for (long k = 0; k < steps; ++k) step();
  }
  const Forces& forces() const { return forces_; }
  const Neighbours& neighbours() const { return nl_; }
  // Net force on the piston: load plus grains.
  double piston_fx() const { return piston_fx_; }
  double piston_fy() const { return piston_fy_; }

  double kinetic_energy() const;
  // Kinetic + elastic + gravitational energy, plus p * piston_y when the
  // piston is free in y (the work of the static load).
  double total_energy() const;

 private:
  // A step's stages (StepStages), over blocks of grains.
  double drift(size_t lo, size_t count) override;
  void drift_piston() override;  // half-kick and drift, and the clock
  bool stale(double max2) override;
  void rebuild() override;
  long pair_forces(size_t first, size_t count) override;
  void kick(size_t lo, size_t count) override;
  // How the step under way advances a law's contact history: by the
  // half-step velocities that drifted the grains (and the piston).
  Advance step_advance();
  void evaluate();
  void piston_force();  // from the load and forces_
  State& s_;
  ForceField field_;
  Neighbours nl_;
  Forces forces_;
  PistonLoad load_;
  PistonFreedom freedom_;
  BlockSchedule schedule_;
  std::vector<double> inv_mass_, inv_inertia_;
  // The half-step velocities of the step under way (see the header comment).
  std::vector<double> half_vx_, half_vy_, half_spin_;
  double half_piston_vx_ = 0.0, half_piston_vy_ = 0.0;
  double piston_fx_ = 0.0, piston_fy_ = 0.0;
};

}  // namespace gr
