// The time step: the period of the stiffest contact, and the steps of the
// preparation and of the drive as fractions of it.
#pragma once
#include "model/state.hpp"

namespace gr {

// The period T of the stiffest contact: two small grains joined by the
// law's stiffness for the time step (the paper's: the Hertz tangent
// stiffness 1.5 g delta^(1/2)), delta the largest of the current overlaps
// and min_overlap.
double contact_period(const State& s, double min_overlap);

// The step of the preparation (pour, FIRE, loading): T/40, which conserves
// the energy of an undamped packing to ~1e-3 (tests/engine.bats).
double stable_dt(const State& s, double min_overlap);

// The drive's default step, T/10 of the state being driven: a factor 3 below
// velocity Verlet's stability limit T/pi, since driven overlaps exceed the
// loaded ones. Its error on eta is stated in gr-drive(1), TIME STEP, and
// printed by bench/accuracy.
inline constexpr double drive_steps_per_period = 10.0;
double drive_dt(const State& s);

}  // namespace gr
