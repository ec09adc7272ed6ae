// The frequency sweep (doc/design.md 2 step 3): a sinusoidal load added to the
// static one, a transient discarded, the wall forces sampled over whole
// cycles, frequency after frequency.
#pragma once
#include <functional>
#include <vector>

#include "engine/frame.hpp"
#include "base/progress.hpp"
#include "model/drive_record.hpp"
#include "model/state.hpp"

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
  std::vector<int> branches;   // the branch of each (plan_sweep); empty: every one up
  long transient = 20, cycles = 50, samples = 64;
  bool independent = false;  // every frequency from the input state
  double dt = 0.0;           // largest step; 0: the state's
  long steps_per_sample = 0; // > 0: exactly this many steps per sample, overriding dt
  // Trajectories (gr-drive --trajectory): on_frame is called with the frame
  // at the end of every frame_every-th sample of the measured cycles,
  // counted from the first of each frequency; 0: never.
  long frame_every = 0;
  std::function<void(const Frame&)> on_frame;
};

// The order a sweep takes its frequencies in (gr-drive --direction): as
// given (rising or falling throughout, or rising and then falling: up, then
// down from the first frequency that does not rise), up (rising), down (falling), or
// updown (rising, then falling back over the same frequencies, the highest
// measured twice, once at the end of each branch), the state carried
// throughout.
enum class Direction { given, up, down, updown };
// "up", "down", "updown"; throws std::invalid_argument with a reason.
Direction parse_direction(const std::string& text);
// Sets ds.omegas to the frequencies in the order of direction d and
// ds.branches to the branch of each: as given, the direction of their order.
void plan_sweep(DriveSettings& ds, std::vector<double> omegas, Direction d);
int branch_of(const DriveSettings& ds, size_t k);

// Refuses settings that cannot give a meaningful record for this state,
// before any step is taken: frequencies repeated, out of order or beyond
// the packing's contact frequencies (within a branch: the highest frequency
// of an updown sweep belongs to both), a step above the stability limit, a
// run too long or too large to hold (usage_error naming the option).
void check_settings(const DriveSettings& settings, const State& loaded);

// Refuses a state the drive cannot load: no static load on the piston (the
// unloaded packing gr-pack writes), so that nothing holds the piston to the
// grains and the drive pushes it away (data_error naming source, with what
// to run first: gr-load).
void check_drivable(const State& loaded, const std::string& source);

// The record of a sweep of loaded that has measured nothing yet.
DriveRecord start_record(const State& loaded, const DriveSettings& settings);

// Why a checkpoint cannot be continued into the sweep `fresh` starts (it
// was made by other settings or from another state), or "" when it can.
std::string cannot_resume(const DriveRecord& checkpoint, const DriveRecord& fresh);
// How the sweep settings `made` (a record's sweep_settings) differ from
// `wanted`, in words: "omega 31 from 0.01 to 0.04, not 31 from 0.01 to 0.05; cycles 8, not 3".
std::string settings_difference(const std::string& made, const std::string& wanted);

// Called after each frequency with the record so far (for checkpoints).
using SweepCallback = std::function<void(const DriveRecord&)>;

// Measures the frequencies rec does not hold yet, going on from where it
// ended (or from loaded, with --independent), and marks it complete. Stops
// with interrupted_error after the current sample once SIGINT or SIGTERM
// is caught (lib/base/interrupt.hpp).
void run_sweep(DriveRecord& rec, const State& loaded, const DriveSettings& settings, Progress& progress,
               const SweepCallback& after_each);

// One frequency, as a sweep measures each: from s, which it advances, the
// transient and then the measured cycles of settings (its omegas unused),
// recorded on the up branch; progress runs from `from` to `to` over it.
// Resonance tracking (protocol/tracking.hpp) drives through this.
FrequencyRecord drive_frequency(State& s, double omega, const DriveSettings& settings, Progress& progress,
                                double from = 0.0, double to = 1.0);

// The whole sweep from the start.
DriveRecord sweep(const State& loaded, const DriveSettings& settings, Progress& progress,
                  const SweepCallback& after_each);

// The steps per sample of a frequency: the fewest whole steps no longer
// than dt_max (or settings.steps_per_sample when given).
long steps_per_sample(double omega, const DriveSettings& settings, double dt_max);

// One line on a finished sweep: its frequencies, cycles, steps and wall time.
std::string sweep_summary(const DriveRecord& r, double seconds);

// Parses "w1,w2,..." or "start:stop:count" or "start:stop:count:log";
// throws std::invalid_argument with a reason, naming the values `what`.
std::vector<double> parse_frequencies(const std::string& text, const std::string& what = "frequencies");

}  // namespace gr
