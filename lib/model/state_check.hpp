// What makes a state one the engine can run: finite numbers, positive sizes
// and masses, non-negative damping, a box that holds the grains, and no two
// grains on top of each other. Checked on every read and import, so that a
// damaged or hand-made state is refused (exit 1) before any run.
#pragma once
#include <string>

#include "base/digest.hpp"

#include "model/state.hpp"

namespace gr {

// Throws data_error naming source and the first fault found. The grains'
// own numbers are checked first (check_grains), then the box around them.
void check_state(const State& s, const std::string& source);
// The grains alone: finite positions, velocities, angles and spins, positive
// finite diameters, masses and moments of inertia. For an import, before
// anything (the box, the piston's mass) is derived from them.
void check_grains(const State& s, const std::string& source);

// How far from the origin (in smallest diameters) the walls may lie. A
// double resolves a coordinate x to x * 1.1e-16: within 1e6 diameters an
// overlap of 1e-6 of a diameter (loaded packings' are 1e-4 to 1e-2) is
// resolved to 1e-4 of itself, and the area of the box is finite.
inline constexpr double max_extent_in_diameters = 1e6;

// A digest of what a state holds (its numbers, not its history), to tell
// whether two runs started from the same state.
std::string state_digest(const State& s);
// A digest of the packing itself (its grains' sizes and the box's walls),
// which loading and driving do not change.
std::string packing_digest(const State& s);

}  // namespace gr
