#include "protocol/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/record_columns.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/strain.hpp"
#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "engine/instability.hpp"
#include "engine/integrator.hpp"
#include "engine/step_size.hpp"
#include "linear/linearise.hpp"
#include "linear/response.hpp"
#include "protocol/predicted_peak.hpp"

namespace gr {

TrackStep measured_step(const State& s, const DriveSettings& ds, const FrequencyRecord& f, long blocks) {
  DriveRecord r;
  r.mode = ds.shear ? "shear" : "compress";
  r.amplitude = ds.amplitude;
  r.cycles = ds.cycles;
  r.samples_per_cycle = ds.samples;
  r.state.walls = s.walls;
  const int c = ds.shear ? 0 : 1;
  const Transmission t = transmission(r, f, c);
  const Strain strain = drive_strain(r, f, c);
  TrackStep k;
  k.omega = f.omega;
  k.phase = t.phase;
  k.phase_sem = phase_standard_error(r, f, c, blocks);
  k.eta = t.eta;
  k.eta_sem = eta_standard_error(r, f, c, blocks);
  k.epsilon = strain.epsilon;
  k.stress = strain.stress;
  k.time = s.time;
  return k;
}

Tracked track_resonance(State& s, const TrackSettings& ts, Progress& progress, double from, double to) {
  Tracked out;
  double omega = ts.omega, slope = ts.slope;
  // The bracket: the highest frequency whose phase lay above the target
  // (below the resonance) and the lowest whose phase lay below it.
  double below = 0, above = HUGE_VAL;
  double last_omega = 0, last_error = 0;
  const double share = (to - from) / static_cast<double>(ts.max_steps);
  for (long k = 0; k < ts.max_steps; ++k) {
    const FrequencyRecord f = drive_frequency(s, omega, ts.drive, progress, from + share * static_cast<double>(k),
                                        from + share * static_cast<double>(k + 1));
    out.cycles += ts.drive.transient + ts.drive.cycles;
    const TrackStep step = measured_step(s, ts.drive, f, ts.blocks);
    out.steps.push_back(step);
    const double error = std::remainder(step.phase - ts.phase, 2 * M_PI);
    if (error > 0) below = std::max(below, omega);
    if (error < 0) above = std::min(above, omega);
    // The slope: the secant of the last two steps where it falls, as a
    // resonance's phase does; otherwise the last one that did.
    if (k > 0 && omega != last_omega) {
      const double secant = (error - last_error) / (omega - last_omega);
      if (secant < 0) slope = secant;
    }
    double next;
    if (error == 0) {
      next = omega;
    } else if (slope < 0) {
      next = omega - error / slope;
    } else {
      // No slope yet: a step towards the target (the phase falls with omega).
      next = omega * (1 + (error > 0 ? ts.first_step : -ts.first_step));
    }
    next = std::clamp(next, omega * (1 - ts.max_step), omega * (1 + ts.max_step));
    // Inside the bracket, where it is closed: the secant of two noisy
    // points may throw the next step past a frequency already on the other side.
    // (A bracket upside down, above below below, is a phase that does not
    // fall through one resonance here: no bracket then.)
    if (below > 0 && above < HUGE_VAL && below < above && !(next > below && next < above)) next = 0.5 * (below + above);
    out.slope = slope;
    if (std::fabs(next - omega) <= ts.tolerance * omega && slope < 0) {
      out.converged = true;
      out.omega0 = next;
      // The phase's noise over |slope|, and the last move: the state a
      // driven packing is in depends on the frequencies it was driven at,
      // which moves the zero by about as much as the steps still move it.
      out.omega0_err = std::hypot(step.phase_sem / std::fabs(slope), next - omega);
      return out;
    }
    last_omega = omega;
    last_error = error;
    omega = next;
  }
  char buf[200];
  std::snprintf(buf, sizeof buf, "the frequency still moved by more than %.3g of itself after %ld steps (last omega %.6g)",
                ts.tolerance, ts.max_steps, omega);
  out.why = buf;
  out.omega0 = omega;
  out.omega0_err = std::nan("");
  return out;
}

const Columns& tracked_columns() {
  static const Columns c = {
      amplitude_column(),
      load_column(),
      {"omega0", "rad/t0",
       "the tracked resonance: where the phase reaches phase_target, by the secant of the last two steps; nan where the "
       "tracking did not converge"},
      {"omega0_err", "rad/t0",
       "standard error of omega0: the last step's phase_sem over |slope| and the last move of the frequency, in "
       "quadrature (see TRACKING)"},
      {"phase_target", "rad", "the phase held, arg(f_b / f_t) at the drive line"},
      {"slope", "t0", "d phase / d omega of the last update (the secant of the last two steps)"},
      epsilon_column(),
      stress_column(),
      {"eta", "1", "eta = S_b / S_t of the last step"},
      {"eta_sem", "1", "standard error of eta over the blocks of the last step"},
      {"steps", "1", "frequencies driven"},
      {"cycles", "1", "drive cycles in all, transients included"},
      {"converged", "1", "1 when the last update moved omega by less than the tolerance, else 0"},
  };
  return c;
}

void add_tracked_row(Table& t, const Tracked& r, const TrackSettings& ts, double static_load) {
  const TrackStep& last = r.steps.back();
  t.add({{"amplitude", ts.drive.amplitude}, {"p", static_load},
         {"omega0", r.converged ? r.omega0 : std::nan("")}, {"omega0_err", r.converged ? r.omega0_err : std::nan("")},
         {"phase_target", ts.phase}, {"slope", r.slope}, {"epsilon", last.epsilon}, {"stress", last.stress},
         {"eta", last.eta}, {"eta_sem", last.eta_sem}, {"steps", static_cast<double>(r.steps.size())},
         {"cycles", static_cast<double>(r.cycles)}, {"converged", r.converged ? 1.0 : 0.0}});
}

const Columns& track_step_columns() {
  static const Columns c = {
      amplitude_column(),
      {"step", "1", "the step, from 0"},
      omega_column(),
      {"phase", "rad", "arg(f_b / f_t) at the drive line over the step's measured cycles, in (-pi, pi]"},
      {"phase_sem", "rad", "standard error of phase over blocks of the measured cycles (--blocks)"},
      {"eta", "1", "transmission S_b / S_t at the drive line"},
      {"eta_sem", "1", "standard error of eta over the same blocks"},
      epsilon_column(),
      stress_column(),
      {"time", "t0", "the packing's time at the end of the step"},
  };
  return c;
}

void add_step_rows(Table& t, const Tracked& r, const TrackSettings& ts) {
  for (size_t k = 0; k < r.steps.size(); ++k) {
    const TrackStep& s = r.steps[k];
    t.add({{"amplitude", ts.drive.amplitude}, {"step", static_cast<double>(k)}, {"omega", s.omega}, {"phase", s.phase},
           {"phase_sem", s.phase_sem}, {"eta", s.eta}, {"eta_sem", s.eta_sem}, {"epsilon", s.epsilon},
           {"stress", s.stress}, {"time", s.time}});
  }
}

LinearResonance linear_resonance(const State& s, bool shear, const std::string& source) {
  LinearResonance r;
  r.omega0 = predicted_peak(s, shear, source).omega0;
  const std::vector<ResponsePoint> at = linear_response(linearise(s, shear), drive_force_per_amplitude, {r.omega0});
  r.phase = std::arg(at[0].bottom / at[0].top);
  return r;
}

void rest_under_load(State& s, double duration, bool shear) {
  if (!(duration > 0)) return;
  PistonLoad load;
  load.p = s.piston.static_load;
  load.shear = shear;
  PistonFreedom freedom;
  freedom.y = true;
  freedom.x = shear;
  // The drive's step (its default, T/10 of the stiffest contact), fitted a
  // whole number of times into the duration.
  const double steps = std::ceil(duration / drive_dt(s) - 1e-9);
  s.dt = duration / steps;
  Integrator run(s, ForceConfig::of(s), load, freedom);
  for (double k = 0; k < steps; k += 1) {
    run.step();
    if (std::fmod(k, 10000.0) == 9999.0) {
      if (interrupt_signal()) throw interrupted_error("while the packing rests under the static load");
      check_bounded(s, true);
    }
  }
  check_bounded(s, true);
}

AmplitudeTrackings track_amplitudes(const State& loaded, TrackSettings ts, const std::vector<double>& amplitudes,
                                    bool ramp, Progress& progress, const std::function<void(const std::string&)>& say) {
  catch_interrupts();
  AmplitudeTrackings out{Table(tracked_columns()), Table(track_step_columns())};
  State s = loaded;
  const double count = static_cast<double>(amplitudes.size());
  for (size_t k = 0; k < amplitudes.size(); ++k) {
    if (!ramp) s = loaded;
    ts.drive.amplitude = amplitudes[k];
    const Tracked r = track_resonance(s, ts, progress, static_cast<double>(k) / count, (k + 1.0) / count);
    add_tracked_row(out.table, r, ts, loaded.piston.static_load);
    add_step_rows(out.steps, r, ts);
    say(r.converged ? printed("A = %.4g: omega0 = %.6g +- %.2g after %zu steps (%ld cycles)", amplitudes[k], r.omega0,
                              r.omega0_err, r.steps.size(), r.cycles)
                    : printed("A = %.4g: not converged: %s", amplitudes[k], r.why.c_str()));
    // The next amplitude starts where this one ended, with its slope.
    ts.omega = r.converged ? r.omega0 : r.steps.back().omega;
    if (r.slope < 0) ts.slope = r.slope;
  }
  out.table.add_history(loaded.history);
  out.steps.add_history(loaded.history);
  return out;
}

}  // namespace gr
