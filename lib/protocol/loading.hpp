// Loading a packing to the static pressure p (doc/design.md 2 step 2).
#pragma once
#include "engine/minimise.hpp"
#include "base/progress.hpp"
#include "model/state.hpp"

namespace gr {

struct LoadSettings {
  double p = 0.005;
  long increments = 10;
  bool gravity = false;    // keep the preparation gravity during loading (and after)
  double piston_mass = 0;  // <= 0: keep the state's
  RelaxSettings relax;
  FrictionChoice law;      // given: the state's law becomes the one chosen, its springs unstretched
};

struct LoadReport {
  long iterations = 0;  // FIRE iterations over all increments
};

// Chooses the law settings.law says, releases the piston and raises the
// load in equal increments to p, the packing brought to rest after each;
// ends at rest with dt chosen afresh.
LoadReport load(State& s, const LoadSettings& settings, Progress& progress);

}  // namespace gr
