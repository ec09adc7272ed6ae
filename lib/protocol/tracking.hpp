// Fixed-phase resonance tracking (gr-track(1)): instead of sweeping the
// drive frequency across the peak, the frequency is moved, step after step,
// to where the phase of the bottom wall's force relative to the top wall's
// at the drive line takes a target value, the value it has at the
// resonance. Each step drives one frequency as a sweep does (transient,
// then measured cycles; protocol/drive.hpp), going on from the state the
// previous step left, and the next frequency is the zero of the phase error
// by the secant through the last two steps, kept inside the bracket the
// steps have found.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "base/progress.hpp"
#include "model/state.hpp"
#include "protocol/drive.hpp"
#include "table/tsv.hpp"

namespace gr {

struct TrackSettings {
  // The drive of each step: mode, amplitude, transient, cycles, samples,
  // dt, steps_per_sample (its omegas are not used).
  DriveSettings drive;
  double omega = 0;   // the first step's frequency
  double phase = 0;   // the target: arg(f_b / f_t) at the drive line, radians
  // The phase's slope d phase / d omega where the tracking starts, if known
  // (< 0: a resonance's phase falls through it); 0: found by a first step
  // of first_step (relative) towards the target.
  double slope = 0;
  double first_step = 0.02;
  double max_step = 0.1;      // the largest relative change of omega in a step
  double tolerance = 1e-3;    // done when the next step would move omega by less (relative)
  long max_steps = 12;
  long blocks = 5;            // of the measured cycles, for the phase's standard error
};

// One step: the frequency driven and what its measured cycles gave.
struct TrackStep {
  double omega = 0, phase = 0, phase_sem = 0, eta = 0, eta_sem = 0, epsilon = 0, stress = 0;
  double time = 0;  // the state's time at the end of the step
};

// What frequency f, driven from s by settings, gives as a step: the
// analysis gr-spectrum gives a record of that one frequency (the state's
// walls for the strain and stress, its time).
TrackStep measured_step(const State& s, const DriveSettings& settings, const FrequencyRecord& f, long blocks);

struct Tracked {
  std::vector<TrackStep> steps;
  bool converged = false;
  // Where the phase error vanishes, by the secant of the last two steps
  // (by the slope when one step was enough), and its standard error: the
  // last step's phase_sem over |slope| and the last move, in quadrature.
  double omega0 = 0, omega0_err = 0;
  double slope = 0;  // d phase / d omega the last update used
  long cycles = 0;   // driven in all
  std::string why;   // when not converged
};

// Tracks the resonance of s, which it advances through every step.
// Throws interrupted_error on SIGINT or SIGTERM and simulation_error for an
// unstable run, as a sweep does.
Tracked track_resonance(State& s, const TrackSettings& settings, Progress& progress, double from = 0.0,
                        double to = 1.0);

// gr-track's table, one row per tracking (the columns gr-nrus(1) reads as
// it reads gr-fit --peak's: amplitude, p, omega0, omega0_err, epsilon), and
// the table of every step (--steps). The strain, stress and eta of a row
// are those of its last step, the one nearest omega0.
const Columns& tracked_columns();
void add_tracked_row(Table& t, const Tracked& r, const TrackSettings& settings, double static_load);
const Columns& track_step_columns();
void add_step_rows(Table& t, const Tracked& r, const TrackSettings& settings);

// gr-track's run: a tracking at each amplitude in turn, each from loaded
// (ramp: from the state the previous one left, as an experiment raises its
// drive), starting where the previous one ended with its slope. The tables
// carry loaded's history; say gets one line per amplitude as it is done.
// Interrupts are caught (interrupted_error, as track_resonance).
struct AmplitudeTrackings {
  Table table;  // tracked_columns, a row per amplitude
  Table steps;  // track_step_columns, every step of every tracking
};
AmplitudeTrackings track_amplitudes(const State& loaded, TrackSettings settings, const std::vector<double>& amplitudes,
                                    bool ramp, Progress& progress, const std::function<void(const std::string&)>& say);

// The resonance of the linear response of s (gr-modes --response): its
// peak, as gr-drive --omega auto finds it, and the phase there: where a
// tracking at small amplitude starts, and the phase it holds.
struct LinearResonance {
  double omega0 = 0, phase = 0;
};
LinearResonance linear_resonance(const State& s, bool shear, const std::string& source);

// The state advanced by duration under the static load alone: no drive, the
// contact damping on, the piston free along the drive's axes.
void rest_under_load(State& s, double duration, bool shear);

}  // namespace gr
