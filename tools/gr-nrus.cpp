// gr-nrus: the experiments' analysis of a resonance driven at several
// amplitudes (nonlinear resonant ultrasound spectroscopy): the shift of
// omega_0 against the dynamic strain, its log-log slope, alpha, a crossover.
#include <iostream>

#include "analysis/nrus.hpp"
#include "base/byte_stream.hpp"
#include "cli/nrus_settings.hpp"
#include "cli/tool.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-nrus";
  t.purpose = "the shift of the resonance against the dynamic strain (NRUS): its log-log slope, alpha, a crossover";
  t.synopsis = "[--reference smallest|FILE] [--fit FILE] [options] [TABLE...] [-o TABLE]";
  t.max_inputs = -1;
  t.description = {
      "gr-nrus reads the resonances of one packing at one load driven at several amplitudes: the rows of "
      "gr-fit --peak tables (one per sweep, as a study makes them; with the strain at the peak, which gr-fit "
      "writes from gr-spectrum's tables) or of a gr-track table (none or - reads standard input). Each row "
      "gives amplitude, omega0, omega0_err and epsilon (and stress, when there). It writes, one row per "
      "amplitude sorted by amplitude, the relative shift Delta omega0 / omega0 = (omega0 - omega0_ref) / "
      "omega0_ref against epsilon, and with --fit FILE the analysis of nonlinear resonant ultrasound "
      "spectroscopy (NRUS; Johnson and Jia, Nature 437, 871 (2005), the paper's Fig. 3) as one row: the "
      "log-log slope of the softening -Delta omega0 / omega0 against epsilon (2 for a classical, Landau, "
      "nonlinearity, 1 for a hysteretic one), the experiments' nonlinear parameter alpha of the hysteretic "
      "law -Delta omega0 / omega0 = alpha epsilon, the coefficient alpha2 of the classical law -Delta "
      "omega0 / omega0 = alpha2 epsilon^2, each with its error and chi^2, and the strain where the slope "
      "changes, where the points show one (see FITS).",
      "omega0_ref, omega0 at epsilon -> 0, is the smallest amplitude's (--reference smallest, the default; "
      "that row is the reference and enters no fit), or the first row of FILE (--reference FILE): gr-fit "
      "--peak of gr-modes --response of the same loaded state, the linear response, read with the same "
      "readout on the same grid as the sweeps. See REFERENCE for which to take. Rows whose omega0 is nan (a "
      "sweep that held no peak, a tracking that did not converge) stay as rows of nan, enter no fit, and are "
      "named on standard error (the reference is then the smallest amplitude with a resonance). "
      "Rows of different p, or of both branches of updown sweeps without --branch, are refused (exit 1); so "
      "are tables without the columns, and fewer than 2 rows. With fewer than 3 softening points the fit "
      "row's slope is nan (alpha needs one), and the tool says why on standard error.",
      "Times and frequencies are in the units of gr-drive(1), the strain is a pure number, the stress is in "
      "f0/a0.",
      gr::table_format};
  t.options = {
      {"reference", 0, OptionKind::text, "smallest", "smallest|FILE",
       "omega0 at epsilon -> 0: the smallest amplitude's row, or the first row of table FILE (see REFERENCE).",
       Bound::none, gr::FileRole::none},
      gr::choice_option("branch", "", {"up", "down"}, "Read only the rows of this branch (of updown sweeps)."),
      {"fit", 0, OptionKind::text, "", "FILE", "Also write the fits, one row, to FILE (see COLUMNS OF --FIT).", Bound::none,
       gr::FileRole::output},
      gr::output_option("the table of shifts"),
      gr::quiet_option(),
  };
  t.sections = {
      {"Fits",
       {"The fits take the points that soften, Delta omega0 < 0, each weighted by its own error omega0_err / "
        "omega0_ref when every such error is finite and positive (else unweighted, errors from the scatter), "
        "as gr-fit(1) weights: the errors those sigmas give, scaled up by sqrt(chi2_dof) where chi^2 is "
        "improbable (probability below 0.001). The errors of epsilon are not used. slope is the weighted "
        "least-squares line through log(-Delta omega0 / omega0) against log epsilon (gr-fit --power-law's "
        "fit), alpha and alpha2 the least-squares coefficients of the two laws through the origin. The "
        "reference's error is common to every point: it enters each parameter's error as half the change "
        "of the parameter between omega0_ref + omega0_ref_err and omega0_ref - omega0_ref_err, in quadrature "
        "with the fit's.",
        "A crossover: a broken line in the logs, continuous at a knot between the second and the last but one "
        "point, is fitted at 401 knots; the best is set against the straight line by the F test of the "
        "improvement of chi^2 (2 and n - 4 degrees of freedom, n points, so 5 points at least), and is "
        "reported only when that probability (crossover_prob) lies below 0.001: the knot chosen to fit best "
        "makes a break look likelier than the F distribution says, so the threshold is strict. Its error is "
        "half the range of knots whose chi^2 lies within max(1, chi2_dof) of the least, slope_low and "
        "slope_high the broken line's slopes."}},
      {"Reference",
       {"Against the smallest amplitude every shift is taken from omega0(epsilon_ref), not from omega0(0): a "
        "law -Delta omega0 / omega0 = c epsilon^s then reads c (epsilon^s - epsilon_ref^s), and the slope "
        "comes out too steep unless epsilon_ref is well below the other strains (a fifth of the next one "
        "puts the shift of that next point 4% low for s = 2, 20% for s = 1). Drive the reference amplitude "
        "small: the studies take A = 0.001 and the analytic test 1e-5. The linear response (--reference "
        "FILE) is the exact epsilon -> 0 limit of the loaded state; but in a packing the first drive cycles "
        "open the weak contacts a loading leaves (gr-modes(1), AGAINST A DRIVEN SWEEP), so a driven peak at "
        "small A need not lie at it; for one grain between the walls it does. Either way, read both with "
        "the same readout on the same grid, so that the readout's own offset cancels in the shifts."}},
      {"One grain between the walls",
       {"The analytic test (tests/nrus.bats). A grain of mass m rests on the bottom wall under a piston of "
        "negligible mass that carries the static load p plus the drive F sin(omega t). Walls act through "
        "image grains (doc/design.md 1): the overlap with the bottom wall is delta = 2 (R - d), d the "
        "centre's height, and the force g delta^(3/2). The piston, massless, passes the applied load to the "
        "grain exactly, so the grain is an oscillator of one degree of freedom on its bottom contact: with y "
        "= R - delta / 2, m y'' = g delta^(3/2) - p - F sin(omega t), that is (m / 2) delta'' + g "
        "delta^(3/2) = p + F sin(omega t), preloaded to g delta0^(3/2) = p. With delta = delta0 + u, "
        "expanded to third order, u'' + w0^2 u + a2 u^2 + a3 u^3 = (2 F / m) sin(omega t), where w0^2 = 3 g "
        "delta0^(1/2) / m, a2 = (3/4) g delta0^(-1/2) / m = w0^2 / (4 delta0) and a3 = -(1/8) g "
        "delta0^(-3/2) / m = -w0^2 / (24 delta0^2).",
        "The backbone of x'' + w0^2 x + a2 x^2 + a3 x^3 = 0 by Lindstedt-Poincare (Landau and Lifshitz, "
        "Mechanics, section 28) is omega = w0 + (3 a3 / (8 w0) - 5 a2^2 / (12 w0^3)) X^2 for the amplitude X "
        "of the first harmonic: 3 a3 / (8 w0) = -w0 / (64 delta0^2) and 5 a2^2 / (12 w0^3) = 5 w0 / (192 "
        "delta0^2), so Delta omega / w0 = -(3 + 5) / 192 (X / delta0)^2 = -(1/24) (X / delta0)^2: a "
        "softening of slope 2 whose coefficient holds neither g nor m. In the grain's displacement a = X / "
        "2 it reads -(1/6) (a / delta0)^2. A driven damped oscillator peaks on its backbone (the drive then "
        "balances the damping alone), and the piston follows the grain: its amplitude is X / 2 to order "
        "1 / Q^2 (the top contact's compression in phase with the drive, a quarter cycle from the "
        "resonant response). With epsilon = (X / 2) / H, H the height of the column (2R - delta0), the "
        "NRUS law is -Delta omega0 / omega0 = alpha2 epsilon^2 with alpha2 = (1/6) (H / delta0)^2, and "
        "slope 2.",
        "How far it holds: the next order of the backbone, found by integrating the conservative "
        "oscillator, raises the coefficient by a factor of about 1 + 0.23 (X / delta0)^2 (2% at X / delta0 "
        "= 0.3, 7% at 0.5), so the test keeps X / delta0 below 0.21, where the response is single valued "
        "(the shift, 0.2%, well below the width, 6.5% at Q = 15.5 with the default damping). The damping "
        "shifts the peak of eta by a fixed fraction of order 1 / Q^2, the same at every amplitude, which "
        "cancels in Delta omega0 / omega0; a piston of mass 0.01 (the test's) adds one percent to the "
        "moving mass, which shifts w0 and not the coefficient. The test finds alpha2 within 2% of (1/6) (H "
        "/ delta0)^2 from the sweeps (local readout) and from gr-track, and the slope 2 within its error."}},
      gr::columns_section("Columns", "One row per amplitude, sorted by amplitude:", gr::nrus_point_columns()),
      gr::columns_section("Columns of --fit", "One row, then p where the input's rows share it:", gr::nrus_fit_columns())};
  t.examples = {{"gr-nrus peak-0.005-*.tsv --fit nrus.tsv -o shift.tsv", "The shifts and the fits of one packing at p = 0.005."},
                {"gr-track -A 0.00001,0.0005,0.001 loaded.h5 | gr-nrus --fit fit.tsv -o shift.tsv", "The same from a tracking."},
                {"gr-nrus --reference linear-peak.tsv peak-*.tsv -o shift.tsv", "Against the linear response's omega0."}};
  t.see_also = {"gr-fit(1)", "gr-track(1)", "gr-spectrum(1)", "gr-modes(1)"};
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::NrusSettings settings = gr::nrus_settings(args);
    gr::NrusTables found = gr::nrus_tables(settings, tool.name, [&](const std::string& what) {
      if (!settings.quiet) std::cerr << tool.name << ": " << what << "\n";
    });
    const std::string line = gr::history_line(tool, args);
    found.shifts.add_history({line});
    std::vector<gr::OutputFile> files = {{settings.output, gr::format_tsv(found.shifts), false}};
    if (found.fit) {
      found.fit->add_history({line});
      files.push_back({*settings.fit, gr::format_tsv(*found.fit), false});
    }
    gr::write_outputs(files);
  });
}
