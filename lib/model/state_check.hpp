// What makes a state one the engine can run: finite numbers, positive sizes
// and masses, non-negative damping, a box that holds the grains, and no two
// grains on top of each other. Checked on every read and import, so that a
// damaged or hand-made state is refused (exit 1) before any run.
#pragma once
#include <string>

#include "model/state.hpp"

namespace gr {

// Throws data_error naming source and the first fault found.
void check_state(const State& s, const std::string& source);

// A digest of what a state holds (its numbers, not its history), to tell
// whether two runs started from the same state.
std::string state_digest(const State& s);
// A digest of the packing itself (its grains' sizes and the box's walls),
// which loading and driving do not change.
std::string packing_digest(const State& s);

}  // namespace gr
