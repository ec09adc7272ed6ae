// All forces on the grains at one instant: grain-grain contacts, image-grain
// walls (doc/design.md 1), gravity, and an optional background drag used only
// while preparing packings. Also the force the grains exert on each wall.
#pragma once
#include <vector>

#include "model/contact_law.hpp"
#include "engine/neighbours.hpp"
#include "model/state.hpp"

namespace gr {

struct ForceConfig {
  ContactLaw law;
  double gravity_x = 0.0, gravity_y = 0.0;
  double drag = 0.0;       // background drag rate: force -drag * m * v (preparation only)
  bool left_wall = true;   // false while the packing is poured (doc/design.md 2, step 1)

  // The model stored in the state, walls closed, no drag.
  static ForceConfig of(const State& s);
  // The same without any velocity-dependent force, for minimisers and energies.
  ForceConfig conservative() const;
};

struct WallForce {
  double x = 0.0, y = 0.0;
};

// The walls in the order their contacts are applied; top is the piston.
enum Wall { left_wall, right_wall, bottom_wall, top_wall };

// Each wall's inward unit normal, and the distance of grain i's centre from it.
inline const double* wall_normal(int wall) {
  static const double normal[4][2] = {{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
  return normal[wall];
}
inline double wall_distance(const State& s, int wall, int i) {
  switch (wall) {
    case left_wall: return s.x[i] - s.walls.left;
    case right_wall: return s.walls.right - s.x[i];
    case bottom_wall: return s.y[i] - s.walls.bottom;
    default: return s.piston.y - s.y[i];
  }
}

// The image-grain contacts of the grains listed near one wall
// (Neighbours::near), in list order: force on the grain and overlap, 0 when
// apart. Kept per grain so that the force on the wall is summed in list
// order after the grains are done, whatever thread did which grain.
struct WallContacts {
  std::vector<double> fx, fy, delta;
};

struct Forces {
  std::vector<double> fx, fy, torque;
  WallForce on_left, on_right, on_bottom, on_top;  // force by the grains on each wall
  long contacts = 0;  // grain-grain contacts
  // Force on grain i of each listed pair, its tangential component, and the
  // overlap (all 0 when apart).
  std::vector<double> pair_fx, pair_fy, pair_ft, pair_delta;
  WallContacts wall[4];  // indexed by Wall
  std::vector<double> surface_speed;  // R w of each grain: scratch of the evaluation
  ContactLaw law;  // of the evaluation
  // A one-off evaluation's copy of the state's contact history, in the
  // order of its neighbour lists: read, never advanced.
  ContactHistory history;

  // Summaries the dynamics does not need, computed when asked.
  double max_overlap() const;  // of a pair or grain-image pair
  double mean_contact_force() const;  // mean elastic normal force (g delta^1.5) over grain-grain contacts
};

// How the grains moved since the contact history last advanced: grain i by
// scale (ux[i], uy[i]) and turned by scale turn[i] (the integrator's
// half-step velocities and its step; FIRE's displacements and 1), the
// piston by (piston_x, piston_y).
struct Motion {
  const double *ux, *uy, *turn;
  double scale;
  double piston_x, piston_y;
};

// A step's evaluation: the motion that advances the history, and the
// history itself (the state's, in the order of the neighbour lists:
// Neighbours::align), which the evaluation advances.
struct Advance {
  Motion motion;
  ContactHistory* history;
};

class ForceField {
 public:
  ForceField(const State& s, const ForceConfig& config);
  // One whole evaluation, on the calling thread: the one-off evaluations,
  // which read the state's contact history and never advance it. (Threads for
  // the force pass alone lost in FIRE: the rest of each iteration stayed on
  // one thread. FIRE runs its whole iteration in stages: engine/minimise.)
  void compute(const State& s, const Neighbours& nl, Forces& out) const;
  // The same as one step by the motion (the linearisation's check in
  // tests/probe.cpp): the contact history advanced by it (s.contacts aligned
  // with nl), once.
  void compute(State& s, const Neighbours& nl, Forces& out, const Motion& motion) const;

  // The same evaluation in stages, for a caller that runs them on threads of
  // its own (BlockSchedule::step, relax): prepare (after every neighbour
  // rebuild); surface_speeds over blocks of grains; when all are done, pair_forces over
  // blocks of pairs (each returns its number of touching pairs); when all are
  // done, grain_forces over blocks of grains; when all are done, finish. Each
  // element is computed from its inputs alone, in a fixed order, so the
  // blocks change no number. With advance (a step), the history advances;
  // without (nullptr), out.history is read.
  void prepare(const State& s, const Neighbours& nl, Forces& out) const;
  void surface_speeds(const State& s, Forces& out, size_t first, size_t count) const;
  long pair_forces(const State& s, const Neighbours& nl, Forces& out, size_t first, size_t count,
                   const Advance* advance = nullptr) const;
  void grain_forces(const State& s, const Neighbours& nl, Forces& out, size_t first, size_t count,
                    const Advance* advance = nullptr) const;
  void finish(Forces& out, long contacts) const;
  // Whether the law keeps a contact history (which steps must advance).
  bool keeps_history() const { return history_ > 0; }
  // Elastic energy of the contacts (not needed by the dynamics, so apart).
  double elastic_energy(const State& s, const Neighbours& nl) const;
  const ForceConfig& config() const { return config_; }

 private:
  ForceConfig config_;
  bool spins_;  // whether the law's tangential velocity includes the spins
  int history_;  // numbers the law keeps per contact
  std::vector<double> radius_;
};

}  // namespace gr
