// The undamped normal modes of a linearised packing, K v = omega^2 M v
// (gr-modes(1)): all of them by a dense solver, or the few nearest a
// frequency by shift-invert Lanczos (Spectra) for large packings; what each
// mode is like, and the density of states.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "linear/linearise.hpp"
#include "model/state.hpp"
#include "table/tsv.hpp"

namespace gr {

struct Modes {
  Eigen::VectorXd omega2;  // ascending
  // Column k: mode k's displacements over all coordinates, v^T M v = 1.
  Eigen::MatrixXd shapes;
  // Coordinates on which no stiffness acts at all (every grain's angle, with
  // no tangential spring; both of a grain with no contact): exact zero modes,
  // left out of the eigensolver. all_modes lists them as unit modes.
  long decoupled = 0;
};

// Every mode, dense; the decoupled coordinates as modes of omega^2 = 0.
Modes all_modes(const Linearised& L);
// The count modes of the coupled coordinates whose omega^2 lie nearest
// near^2 (near = 0: the lowest), by shift-invert Lanczos. Throws
// simulation_error when it does not converge.
Modes nearest_modes(const Linearised& L, long count, double near);

// A mode's omega^2 below this times the largest |omega^2| counts as zero.
inline constexpr double zero_mode_tolerance = 1e-7;

struct ModeTraits {
  double omega2, omega;  // omega = sign(omega^2) sqrt|omega^2|: negative for an unstable mode
  // (sum_i w_i)^2 / (N sum_i w_i^2), w_i grain i's share of the mode's
  // kinetic energy (v_a^2 m_a over its x, y and angle): 1 when all grains
  // move alike, 1/N for one grain alone.
  double participation;
  double piston, rotation;  // shares of the kinetic energy in the piston and in the angles
  double drive;             // v at the driven coordinate: the mode's coupling to the drive force
  double top, bottom;       // elastic force of the grains on each wall per unit modal amplitude
};
ModeTraits traits(const Linearised& L, const Modes& m, Eigen::Index k);

struct DensityBin {
  double omega, count, density;  // bin centre; modes in it; count / (modes counted * bin width)
};
// The histogram of omega over the modes above zero, from 0 to the largest.
std::vector<DensityBin> density_of_states(const Eigen::VectorXd& omega2, long bins);

// One row per mode: mode omega omega2 participation piston rotation drive top bottom.
// The columns of the three tables (man page COLUMNS sections).
const Columns& modes_columns();
const Columns& shapes_columns();
const Columns& density_columns();
Table modes_table(const Linearised& L, const Modes& m);
// The grains' displacements in the count lowest modes above zero: mode omega
// i x y diameter dx dy (dx, dy of the mass-normalised shape), for drawing.
Table shapes_table(const State& s, const Linearised& L, const Modes& m, long count);
// omega count dos.
Table density_table(const std::vector<DensityBin>& bins);

// The modes counted as zero (|omega^2| at most zero_mode_tolerance times the
// largest), and those below them (omega^2 < 0: unstable).
struct ZeroModes {
  long zero = 0, unstable = 0;
};
ZeroModes count_zero_modes(const Eigen::VectorXd& omega2, double largest);

}  // namespace gr
