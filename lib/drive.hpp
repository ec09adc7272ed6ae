// The frequency sweep (DESIGN.md 2 step 3): a sinusoidal load added to the
// static one, a transient discarded, the wall forces sampled over whole
// cycles, frequency after frequency.
#pragma once
#include <functional>
#include <vector>

#include "progress.hpp"
#include "record.hpp"
#include "state.hpp"

namespace gr {

// The convention for the drive amplitude: the force on the piston is
// A / 10 sin(omega t). With the paper's 26 grains under the piston this gives
// its stated 1.15e-4 per grain for A = 0.030, while p stays the total static
// force (1.92e-4 per grain for p = 0.005); see gr-drive(1).
inline constexpr double drive_force_per_amplitude = 0.1;

struct DriveSettings {
  bool shear = false;
  double amplitude = 0.0;      // A
  std::vector<double> omegas;  // swept in this order
  long transient = 20, cycles = 50, samples = 64;
  bool independent = false;  // every frequency from the input state
  double dt = 0.0;           // largest step; 0: the state's
  long steps_per_sample = 0; // > 0: exactly this many steps per sample, overriding dt
};

// Called after each frequency with the record so far (for checkpoints).
using SweepCallback = std::function<void(const DriveRecord&)>;

DriveRecord sweep(const State& loaded, const DriveSettings& settings, Progress& progress,
                  const SweepCallback& after_each);

// One line on a finished sweep: its frequencies, cycles, steps and wall time.
std::string sweep_summary(const DriveRecord& r, double seconds);

// Parses "w1,w2,..." or "start:stop:count" or "start:stop:count:log";
// throws std::invalid_argument with a reason.
std::vector<double> parse_frequencies(const std::string& text);

}  // namespace gr
