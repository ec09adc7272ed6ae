#include "cli/track_options.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "base/error.hpp"
#include "model/drive_record.hpp"
#include "table/tsv.hpp"

namespace gr {

std::vector<OptionSpec> tracking_options(const std::string& what) {
  return {
      choice_option("mode", "compress", {"compress", "shear"}, "Drive along y (compress) or x (shear)."),
      {"omega", 0, OptionKind::text, "auto", "W|auto",
       "Where " + what + " starts: a frequency, or auto, the peak of the linear response of the input state "
       "(gr-modes --response; see TRACKING).",
       Bound::none},
      {"phase", 0, OptionKind::text, "auto", "PHI|auto",
       "The phase held, arg(f_b / f_t) at the drive line in radians, or auto: the linear response's phase at its "
       "peak (see TRACKING).",
       Bound::none},
      {"transient", 0, OptionKind::integer, "20", "CYCLES", "Cycles discarded at each step of " + what + ".",
       Bound::non_negative, FileRole::none, static_cast<double>(max_cycles)},
      {"cycles", 0, OptionKind::integer, "20", "CYCLES", "Cycles measured at each step.", Bound::positive,
       FileRole::none, static_cast<double>(max_cycles)},
      {"samples", 0, OptionKind::integer, "64", "N", "Samples per cycle, at least 3.", Bound::positive, FileRole::none,
       static_cast<double>(max_samples_per_cycle)},
      OptionSpec{"blocks", 0, OptionKind::integer, "5", "B",
       "Blocks of the measured cycles for the standard errors of the phase and eta, of 2 cycles or more.",
       Bound::positive}
          .with_min(2),
      {"dt", 0, OptionKind::real, "0", "DT", "Largest time step; 0: gr-drive's default (gr-drive(1), TIME STEP).",
       Bound::non_negative},
      {"steps-per-sample", 0, OptionKind::integer, "0", "K", "Exactly K steps per sample, as gr-drive's; 0: from DT.",
       Bound::non_negative, FileRole::none, static_cast<double>(max_steps_per_sample)},
      {"tolerance", 0, OptionKind::real, "1e-3", "TOL",
       "Done when the next step would move the frequency by less than TOL of itself.", Bound::positive},
      {"max-steps", 0, OptionKind::integer, "12", "K", "At most K steps; then the tracking has not converged.",
       Bound::positive, FileRole::none, 1e4},
      OptionSpec{"first-step", 0, OptionKind::real, "0.02", "F",
       "Without a slope yet, the first step moves the frequency by F of itself towards the target.", Bound::positive}
          .with_below(1),
  };
}

namespace {

double number_or_auto(const Args& args, const std::string& name, bool& is_auto) {
  const std::string& text = args.text(name);
  is_auto = text == "auto";
  if (is_auto) return 0;
  double v = 0;
  if (!parse_number(text, v) || !std::isfinite(v)) throw usage_error("--" + name, "must be a number or auto, got '" + text + "'");
  return v;
}

}  // namespace

TrackSettings tracking_from(const ToolSpec& tool, const Args& args, State& s) {
  const std::string source = args.input() == "-" ? "standard input" : args.input();
  TrackSettings ts;
  ts.drive.shear = args.text("mode") == "shear";
  ts.drive.transient = args.integer("transient");
  ts.drive.cycles = args.integer("cycles");
  ts.drive.samples = args.integer("samples");
  ts.drive.dt = args.real("dt");
  ts.drive.steps_per_sample = args.integer("steps-per-sample");
  ts.blocks = args.integer("blocks");  // at least 2 by the table
  if (ts.drive.cycles < 2 * ts.blocks)
    throw usage_error("--cycles", "must be at least twice --blocks (" + std::to_string(ts.blocks) + "), so that each block holds 2 cycles");
  ts.tolerance = args.real("tolerance");
  ts.max_steps = args.integer("max-steps");
  ts.first_step = args.real("first-step");  // below 1 by the table
  bool omega_auto = false, phase_auto = false;
  ts.omega = number_or_auto(args, "omega", omega_auto);
  ts.phase = number_or_auto(args, "phase", phase_auto);
  if (!omega_auto && !(ts.omega > 0)) throw usage_error("--omega", "must be positive");
  std::string history = history_line(tool, args);
  if (omega_auto || phase_auto) {
    const LinearResonance r = linear_resonance(s, ts.drive.shear, source);
    if (omega_auto) ts.omega = r.omega0;
    if (phase_auto) ts.phase = r.phase;
    char buf[200];
    std::snprintf(buf, sizeof buf, "[the linear response's peak: omega0 %.17g, phase %.17g%s%s]", r.omega0, r.phase,
                  omega_auto ? "; --omega auto starts there" : "", phase_auto ? "; --phase auto holds it" : "");
    history += std::string(" ") + buf;
    if (!args.flag("quiet")) std::fprintf(stderr, "%s: %s\n", tool.name.c_str(), buf);
  }
  ts.drive.omegas = {ts.omega};
  check_settings(ts.drive, s);
  s.history.push_back(history);
  return ts;
}

ManSection tracking_section() {
  return {"Tracking",
          {"A tracking drives the packing as gr-drive(1) does, one frequency after another, each going on from the "
           "state the previous left (the drive phase starting at zero at each: every step holds whole cycles, "
           "so the drive force is continuous): TRANSIENT cycles discarded, then CYCLES measured. From the "
           "measured cycles it takes the phase of the bottom wall's force relative to the top wall's at the "
           "drive line, as gr-spectrum(1) writes it (arg(X_b / X_t) of the drive bin), and its standard error "
           "over BLOCKS blocks of whole cycles. The next frequency is where the phase error, (phase - PHI) "
           "wrapped to (-pi, pi], vanishes on the secant through the last two steps; before a second step, or "
           "where the secant rises, by the last slope that fell, or a first step of --first-step towards the "
           "target. The phase falls through a resonance, so a phase above PHI means a frequency below it. Steps "
           "are kept within a tenth of the frequency and, once steps on both sides of the target are known, "
           "between the nearest two. The tracking has converged when the next step would move the frequency "
           "by less than TOL of itself: omega0 is that next frequency. Its error omega0_err holds the last step's "
           "phase_sem over |slope| and, in quadrature, that last move: a driven packing's state depends on the "
           "frequencies it was driven at, and a tracking of one 700-grain packing at A = 0.002 (p = 0.005) "
           "started at 0.0272, 0.02739 and 0.0276 ended 0.11% apart, several times its phase_sem over |slope| "
           "and about as far as its steps still moved it. A smaller TOL costs steps.",
           "Fixed-phase resonance tracking holds the phase the resonance has (after Kober, Zeman and "
           "Scalerandi): what that phase is must come from elsewhere. --phase auto takes the phase of the "
           "linear response of the input state (gr-modes --response, the same code) at its peak, the "
           "frequency of the largest eta: for one grain between the walls this is pi/2 plus a damping term, "
           "since the forces of the grains on the two walls point in opposite directions (their phase is pi "
           "below the resonance and 0 far above it). A tracking holds that phase also where the drive moves "
           "the peak; for a single oscillator, whose phase at the peak of the response does not depend on the "
           "amplitude (the backbone, where the drive balances the damping alone), it finds the driven peak. "
           "For a packing the phase at the driven peak may differ from the linear one; give it with --phase "
           "(the phase column of a sweep at its peak). Where a rising sweep jumps onto a flat top, the phase "
           "falls along the top while eta hardly changes, and the two readings pick different points of it: "
           "in one 700-grain packing at p = 0.005, A = 0.020 (bench/tracking, seed 2) eta stayed within 4% "
           "from omega = 0.021 to 0.026 while the phase fell from 1.66 to 1.09; the tracking held the linear "
           "peak's 1.62 at 0.0217, the sweep's local readout found 0.0241, and their difference was 12 "
           "combined errors, errors that measure the noise of eta and of the phase, not the width of the top.",
           "Its cost is (TRANSIENT + CYCLES) cycles a step, a few steps per amplitude: 40 cycles a step by "
           "default, against 70 for each frequency of a sweep (bench/tracking prints both for the same "
           "packings)."}};
}

std::vector<double> amplitudes_from(const Args& args) {
  try {
    return parse_frequencies(args.text("amplitude"), "amplitudes");
  } catch (const std::invalid_argument& e) {
    throw usage_error("--amplitude", e.what());
  }
}

}  // namespace gr
