// The check that a run stayed stable.
#pragma once
#include "model/state.hpp"

namespace gr {

// Throws simulation_error, naming the time, when a value is not finite or a
// grain has left the box (a run that became unstable).
void check_bounded(const State& s, bool left_wall);

}  // namespace gr
