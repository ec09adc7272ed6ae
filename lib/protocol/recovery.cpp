#include "protocol/recovery.hpp"

#include <cmath>

#include "analysis/record_columns.hpp"
#include "analysis/strain.hpp"
#include "base/error.hpp"
#include "base/interrupt.hpp"

namespace gr {

Recovery recover(const State& loaded, const RecoverySettings& rs, Progress& progress) {
  Recovery out;
  const double stages = static_cast<double>(rs.waits.size() + 2);
  // The reference: the unconditioned state's resonance.
  {
    State copy = loaded;
    out.before = track_resonance(copy, rs.probe, progress, 0.0, 1.0 / stages);
    if (!out.before.converged)
      throw simulation_error("the probe of the input state did not converge: " + out.before.why +
                             " (another --omega or --phase, more --max-steps)");
  }
  // The conditioning drive, measured throughout.
  State s = loaded;
  out.condition_omega = rs.condition_omega > 0 ? rs.condition_omega : out.before.omega0;
  const FrequencyRecord f = drive_frequency(s, out.condition_omega, rs.condition, progress, 1.0 / stages, 2.0 / stages);
  const TrackStep measured = measured_step(s, rs.condition, f, 2);
  out.condition_eta = measured.eta;
  out.condition_epsilon = measured.epsilon;
  // The drive ends at a whole cycle, where its force is zero; then rest,
  // probing a copy at each waiting time.
  TrackSettings probe = rs.probe;
  probe.omega = out.before.omega0;
  probe.slope = out.before.slope;
  double waited = 0;
  for (size_t k = 0; k < rs.waits.size(); ++k) {
    rest_under_load(s, rs.waits[k] - waited, rs.condition.shear);
    waited = rs.waits[k];
    State copy = s;
    RecoveryProbe p;
    p.wait = waited;
    p.tracked = track_resonance(copy, probe, progress, (k + 2.0) / stages, (k + 3.0) / stages);
    if (p.tracked.converged) probe.omega = p.tracked.omega0;
    if (p.tracked.slope < 0) probe.slope = p.tracked.slope;
    out.after.push_back(std::move(p));
  }
  progress.finish();
  return out;
}

const Columns& recovery_columns() {
  static const Columns c = {
      {"wait", "t0", "time since the drive was removed, the packing resting under the static load alone"},
      {"wait_cycles", "1", "the same in periods of the conditioning drive, wait condition_omega / 2 pi"},
      {"omega0", "rad/t0", "the probe's resonance at this waiting time (nan where its tracking did not converge)"},
      {"omega0_err", "rad/t0", "its standard error (gr-track(1), omega0_err)"},
      {"omega0_before", "rad/t0", "the probe's resonance of the input state, before conditioning"},
      {"omega0_before_err", "rad/t0", "its standard error"},
      {"shift", "1", "(omega0 - omega0_before) / omega0_before: negative while the packing is softer than before"},
      {"shift_err", "1", "standard error of shift, both errors in quadrature"},
      epsilon_column(),
      {"eta", "1", "eta of the probe's last step"},
      {"steps", "1", "the probe's steps"},
      {"probe_time", "t0", "how long the probe drove its copy (its steps' cycles in time): it averages over this"},
      {"converged", "1", "1 where the probe's tracking converged, else 0"},
      amplitude_column(),
      load_column(),
      {"condition_amplitude", "f0", "the conditioning drive's amplitude A"},
      {"condition_omega", "rad/t0", "the conditioning drive's frequency"},
      {"condition_cycles", "1", "the conditioning drive's cycles"},
      {"condition_eta", "1", "eta over the conditioning cycles"},
      {"condition_epsilon", "1", "the dynamic strain over the conditioning cycles"},
  };
  return c;
}

void add_recovery_rows(Table& t, const Recovery& r, const RecoverySettings& rs, double static_load) {
  const double nan = std::nan("");
  const double w0 = r.before.omega0, e0 = r.before.omega0_err;
  for (const RecoveryProbe& p : r.after) {
    const Tracked& k = p.tracked;
    const double w = k.converged ? k.omega0 : nan, e = k.converged ? k.omega0_err : nan;
    double probe_time = 0;
    for (const TrackStep& s : k.steps)
      probe_time += 2 * M_PI / s.omega * static_cast<double>(rs.probe.drive.transient + rs.probe.drive.cycles);
    t.add({{"wait", p.wait}, {"wait_cycles", p.wait * r.condition_omega / (2 * M_PI)}, {"omega0", w},
           {"omega0_err", e}, {"omega0_before", w0}, {"omega0_before_err", e0}, {"shift", (w - w0) / w0},
           {"shift_err", std::hypot(e, w / w0 * e0) / w0}, {"epsilon", k.steps.back().epsilon},
           {"eta", k.steps.back().eta}, {"steps", static_cast<double>(k.steps.size())}, {"probe_time", probe_time},
           {"converged", k.converged ? 1.0 : 0.0}, {"amplitude", rs.probe.drive.amplitude}, {"p", static_load},
           {"condition_amplitude", rs.condition.amplitude}, {"condition_omega", r.condition_omega},
           {"condition_cycles", static_cast<double>(rs.condition.cycles)}, {"condition_eta", r.condition_eta},
           {"condition_epsilon", r.condition_epsilon}});
  }
}

RecoveryTable recovery_table(const State& loaded, const RecoverySettings& rs, Progress& progress) {
  catch_interrupts();
  const Recovery r = recover(loaded, rs, progress);
  RecoveryTable out{Table(recovery_columns()), {}};
  add_recovery_rows(out.table, r, rs, loaded.piston.static_load);
  out.table.add_history(loaded.history);
  out.summary.push_back(printed("before: omega0 = %.6g +- %.2g; conditioned at omega %.6g, A = %.4g, %ld cycles (eta %.4g)",
                                r.before.omega0, r.before.omega0_err, r.condition_omega, rs.condition.amplitude,
                                rs.condition.cycles, r.condition_eta));
  for (const RecoveryProbe& p : r.after)
    if (p.tracked.converged)
      out.summary.push_back(printed("wait %.4g: omega0 = %.6g +- %.2g (shift %+.3g)", p.wait, p.tracked.omega0,
                                    p.tracked.omega0_err, (p.tracked.omega0 - r.before.omega0) / r.before.omega0));
    else
      out.summary.push_back(printed("wait %.4g: the probe did not converge: %s", p.wait, p.tracked.why.c_str()));
  return out;
}

}  // namespace gr
