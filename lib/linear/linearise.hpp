// The equations of motion linearised about a packing at rest (gr-modes(1)):
// M q'' + C q' + K q = f, q the grains' x, y and angle and the piston's free
// coordinates, from the contact law of the engine (doc/design.md 1); and the
// forces of the grains on the top and bottom walls as linear functionals of
// q and q'.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "model/state.hpp"

namespace gr {

// The force of the grains on one wall, along the measured component, to
// first order about the static state: f = static + k . q + c . q'.
struct WallResponse {
  Eigen::VectorXd k, c;
};

struct Linearised {
  // Coordinates: 3i, 3i + 1, 3i + 2 are grain i's x, y and angle; then the
  // piston's y, then, when shearing, its x.
  size_t grains = 0;
  int piston_y = -1, piston_x = -1;
  bool shear = false;
  int drive = -1;      // the coordinate the drive pushes (piston y, or x when shearing)
  int component = 1;   // of the wall forces measured: 0 x (shear), 1 y (compress)
  Eigen::VectorXd mass;  // the diagonal of M: m, m, I per grain, the piston's mass
  // K: Hertz normal stiffness and the pre-stress term of each contact; C: its
  // normal and tangential (contact-point) damping.
  Eigen::SparseMatrix<double> stiffness, damping;
  WallResponse top, bottom;
  long pair_contacts = 0, wall_contacts = 0;

  Eigen::Index size() const { return mass.size(); }
};

// The piston moves in y; when shearing in x as well, as in gr-drive(1).
Linearised linearise(const State& s, bool shear);

// The grains' angles that no stiffness acts on: all of them without a
// tangential spring, else those of the grains without contact.
long free_angles(const Linearised& L);

}  // namespace gr
