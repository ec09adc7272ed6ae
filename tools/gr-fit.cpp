// gr-fit: the resonance omega_0 of a swept eta(omega), its jumps and
// hysteresis, or a power-law exponent.
#include <iostream>

#include "analysis/branches.hpp"
#include "analysis/fit.hpp"
#include "analysis/hysteresis.hpp"
#include "analysis/jumps.hpp"
#include "analysis/readout.hpp"
#include "analysis/strain.hpp"
#include "base/byte_stream.hpp"
#include "base/error.hpp"
#include "cli/fit_settings.hpp"
#include "cli/tool.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-fit";
  t.purpose = "read the resonance peak of eta(omega), its jumps and hysteresis, or fit a power law, from a table";
  t.synopsis = "--peak | --jumps | --hysteresis | --power-law [options] [TABLE...] [-o TABLE]";
  t.max_inputs = -1;
  t.description = {
      "gr-fit reads TSV tables (none or - reads standard input; several are joined, and must name the same "
      "columns) and picks two columns by name, Y (default eta) against X (default omega).",
      "With --peak it reads the resonance omega0 off the curve as --readout says (see READOUTS; default max, "
      "the paper's reading) and writes omega0 with its standard error, split into its statistical part and "
      "what the frequency grid cannot resolve, the peak's height over a baseline, its full width at half "
      "height and Q = omega0 / width, each with its error where defined, the range of X the readout used, "
      "and the bracket of the curve's largest jump (see JUMPS). A table with a branch column (gr-spectrum of "
      "an updown sweep, or of an up and a down record) is read branch by branch, one row each, the up "
      "branch first; --branch reads one. A curve whose largest Y is its first or last point holds no peak "
      "(extend the sweep past it), nor does one the lorentzian fit cannot settle on: gr-fit then fails "
      "(exit 1), or with --no-fit nan writes that branch's row of nan, says so on standard error, and exits "
      "0.",
      "With --jumps it writes the table it read with the column jump added, 1 on each row whose Y jumped "
      "from the previous frequency of its branch (see JUMPS): eta of gr-spectrum, or z_mean of gr-contacts "
      "with --y z_mean. With --hysteresis it reads a table holding both branches and writes one row: where "
      "each jumps, their difference, and the area between the two curves (see HYSTERESIS).",
      "With --power-law it fits Y = c X^beta by linear least squares on log Y against log X (GSL) and writes "
      "beta and c with their standard errors, the number of points and chi2_dof. Fewer than 3 points fail, "
      "or with --no-fit nan give the row of nan.",
      "The lorentzian readout and the power law weight each point by its error of Y, sigma, when the table "
      "has one (--y-err: by default the column Y_sem or else Y_err, so eta_sem of gr-spectrum for a peak and "
      "omega0_err of gr-fit --peak for a power law of omega0; a power law takes sigma / Y as the error of "
      "log Y), and every point fitted has a finite sigma > 0: weighted least squares, by 1 / sigma^2. The "
      "standard errors are then those the sigmas give (the covariance (J^T W J)^-1, not scaled by the "
      "scatter), which cover the truth at their stated rate when the sigmas are right; chi2_dof, the chi^2 "
      "per degree of freedom, says whether they are: near 1 within about sqrt(2 / dof). Where chi^2 is so "
      "large that it has probability below 0.001 with the sigmas right, the points scatter more than their "
      "errors say or the model does not describe them: the errors are then scaled up by sqrt(chi2_dof), to "
      "those the scatter about the fit gives, and gr-fit says so. Otherwise (no such column, as in tables of "
      "older gr-spectrum, or a sigma that is nan or 0, as in gr-modes --response) the fit is unweighted and "
      "the errors come from the scatter of the points about the fit; chi2_dof is nan. The readouts max and "
      "local weight nothing: they use sigma only for their statistical error. Which errors were used is said "
      "on standard error (unless --quiet) and in the history of the output.",
      "Every input column other than X, Y and its error whose value is the same in all rows (say amplitude "
      "or p in a gr-spectrum table) is copied into the output row, after the columns listed below, and so is "
      "the branch of each row, so that fits of several sweeps can be joined into a table of omega0 against "
      "p or A. Units written X and Y below are those of the fitted columns (taken from the input's units "
      "line).",
      "With --columns no fit is made: the table the fit would write for these inputs is written with nan "
      "in every fitted column (the copied columns keep their values).",
      gr::table_format};
  t.options = {
      {"peak", 0, OptionKind::flag, "", "", "Read the resonance peak.", Bound::none},
      {"jumps", 0, OptionKind::flag, "", "", "Mark the jumps of Y in the table.", Bound::none},
      {"hysteresis", 0, OptionKind::flag, "", "", "The hysteresis between the up and the down branch.", Bound::none},
      gr::OptionSpec{"power-law", 0, OptionKind::flag, "", "", "Fit a power law.", Bound::none}.with_needs({"x", "y"}),
      gr::choice_option("readout", gr::readout_name(gr::default_readout), {"max", "local", "lorentzian"},
                        "With --peak, how omega0 is read off the curve (see READOUTS).")
          .with_needs({"peak"}),
      gr::choice_option("branch", "", {"up", "down"},
                        "With --peak or --jumps, read only the rows of this branch; default every branch present, "
                        "one after the other.")
          .with_needs({"peak|jumps"}),
      {"x", 0, OptionKind::text, "", "NAME", "Column of X; default omega, but for --power-law.", Bound::none},
      {"y", 0, OptionKind::text, "", "NAME", "Column of Y; default eta, but for --power-law.", Bound::none},
      {"y-err", 0, OptionKind::text, "", "NAME",
       "Column of the standard errors of Y; none: none. Default Y_sem, else Y_err, when the table has it.",
       Bound::none},
      gr::OptionSpec{"curve", 0, OptionKind::text, "", "FILE",
       "With --peak, also write the curve omega0 is read off (columns X and Y, and branch: the fitted split "
       "Lorentzian over its window for lorentzian, the parabola through the largest Y and its neighbours for "
       "local; none for max, nor where local read a jump) to FILE, for plotting.",
       Bound::none, gr::FileRole::output}
          .with_needs({"peak"})
          .with_excludes({"columns"}),
      gr::choice_option("no-fit", "fail", {"fail", "nan"},
                        "Where the data hold no peak (--peak) or fewer than 3 points (--power-law): fail (exit 1), "
                        "or nan: write the row of nan, say why on standard error and exit 0. A table that cannot "
                        "be read, a missing column or a usage error fail either way."),
      {"columns", 0, OptionKind::flag, "", "",
       "Write the table of the fit with a row of nan instead of fitting (see above).", Bound::none},
      gr::output_option("the table"),
      gr::quiet_option(),
  };
  t.groups = {{gr::GroupRule::exactly_one, {"peak", "jumps", "hysteresis", "power-law"}}};
  t.sections = {
      {"Readouts",
       {"A softening resonance driven hard is not a Lorentzian (gr-drive(1), DIRECTIONS). Swept up, eta climbs "
        "on the lower branch, jumps up between two neighbouring frequencies where that branch ends, and falls "
        "slowly over the upper branch; swept down it climbs the upper branch past its top and jumps down at a "
        "lower frequency. The readouts mean different things on such a curve; each error omega0_err is its "
        "statistical part omega0_stat and what the grid cannot resolve, omega0_grid, in quadrature.",
        "max: the frequency of the largest eta measured, the paper's \"peak value omega_0\" read off each "
        "curve. Swept up, the first frequency after the jump; swept down, the measured frequency nearest the "
        "top of the upper branch; on a smooth peak, its grid point. omega0_grid is half the mean spacing to "
        "its two neighbours (the maximum of the curve the sweep followed lies between them, and the grid "
        "does not say where); omega0_stat is the spread of that frequency over 1000 resamplings of eta "
        "within eta_sem (seeded: the same table gives the same numbers), nonzero where a neighbour comes "
        "within noise of the largest eta. The peak's height is its eta over the lowest eta of the branch; "
        "width is where the curve, interpolated linearly, crosses half that height (nan on a side where it "
        "does not fall so far), its grid part half the interval each crossing lies in.",
        "local: the top of the curve the sweep followed, resolved between grid points. Where no jump lies "
        "beside the largest eta, the vertex of the parabola through it and its two neighbours; omega0_grid "
        "is how far that vertex moves when the quadratic is fitted to the five points about the maximum "
        "instead (the model's dependence on which grid points enter; half the spacing where fewer than five "
        "of one branch lie there). Where the sweep jumped onto the largest eta (its previous frequency, in "
        "the order swept, lies across a jump), the curve it followed was highest just after the jump: omega0 "
        "is the middle of the jump's bracket and omega0_grid half the bracket; swept up on a softening peak "
        "this is the jump-up frequency. Where the sweep jumped off its branch right after the largest eta "
        "(swept down on a softening peak, at the top), the top lies between the two neighbours: omega0 is "
        "the largest eta's frequency and omega0_grid half the interval between the neighbours. omega0_stat "
        "as for max. Between grid points the only better answer is a finer grid (gr-drive(1), DIRECTIONS).",
        "lorentzian: the maximum of the split Lorentzian Y = baseline + height / (1 + u^2), u = (X - omega0) "
        "/ h_left below omega0 and (X - omega0) / h_right above it, fitted by nonlinear least squares (GSL, "
        "trust region) to the contiguous points above a quarter of the peak's height over the lowest Y, one "
        "point more on each side and at least 6 in all. It models a peak of one shape; on the up sweep of a "
        "softening peak it puts omega0 inside the plateau after the jump, where neither branch has its top, "
        "and chi2_dof says the model does not describe the curve (4353 on the demo's sweep). Weighted by "
        "eta_sem, which is smallest where eta is smallest, such a fit follows the low flanks: weighting is "
        "right for a peak the model describes (the errors then cover the truth at their stated rate), and "
        "on these curves the choice of weights decides which part of the wrong model matches; --y-err none "
        "fits every point alike. omega0_stat is the fit's error. omega0_grid is what the points the window "
        "holds leave open: where chi^2 rejects the model, how far omega0 moves when the outermost point of "
        "the window on each side is left out (half the window where the narrower window holds no peak the "
        "fit settles on: 0.009 on the demo's sweep); and at least half the spacing at omega0 where a fitted "
        "half width is narrower than it (the fitted maximum then lies between points that do not sample "
        "it). A fit chi^2 accepts has its covariance for both: omega0_grid is then 0.",
        "Why max is the default: it is what the paper reads (\"the peak value omega_0\" of each curve, its "
        "Fig. 2), it is defined on every curve that has a largest point inside the sweep, whatever its shape, "
        "and its error is what the grid leaves open. On the demo's sweep (700 grains, p = 0.005, A = 0.025, "
        "31 frequencies) max reads 0.019 +- 0.0005, the first frequency past the jump, local 0.0185 +- "
        "0.0005, the middle of the jump, and the lorentzian 0.0225 +- 0.009, 18% higher, inside the plateau "
        "(README, Trends, gives the paper's trends under each readout side by side). local is the readout "
        "to use where the grid is coarse against a smooth peak, or to place a jump to its bracket's "
        "middle. On the linear peak of a damped oscillator (Q = 5, tests/readout.bats) max and local cover "
        "its top, and the split Lorentzian's maximum lies 0.2-0.8% above it, beyond its error: the model's "
        "own bias."}},
      {"Jumps",
       {"A step of Y between two neighbouring frequencies of one branch (in X) is a jump when its slope is at "
        "least 4 times the larger of the slopes beside it, the curve's local trend (slopes, so that a grid of "
        "mixed spacing, a finer sweep across a bracket, is judged as a uniform one), and it is at least 4 "
        "standard errors of the step: from the errors of Y, or where the points have none (z_mean) from the "
        "curve's own scatter, the median of its second differences. Two neighbouring steps cannot both be "
        "one-step jumps. Where the frequency in the middle of a jump caught the packing changing (its eta "
        "between the branches, its eta_sem large), two steps of one sign together are the jump when their "
        "slope is at least 4 times the slopes beside the pair: on the grid of every second point they would be "
        "a one-step jump; --jumps then marks both rows. A peak narrower than about the grid spacing (a "
        "Lorentzian of half width below 0.78 spacings, at the worst placing of a uniform grid; below 1.2 "
        "for two steps) looks like a jump to these rules: the grid does not resolve it. On a 700-grain "
        "packing at p = 0.005, A = 0.025 eta jumps by 2.5 times (6 against steps of 0.8 and 0.5 beside it) "
        "and <Z_c> drops from 3.52 to 2.89 at the same step. --peak writes the bracket of each branch's "
        "largest jump (jump_lo, jump_hi), --jumps marks every jump in the table, --hysteresis uses the "
        "largest of each branch."}},
      {"Hysteresis",
       {"--hysteresis reads the up and the down branch of one sweep (an updown record, or an up and a down "
        "record given to gr-spectrum together) and writes where each jumps (the middle of the bracket of its "
        "largest jump, with half the bracket as its error: a jump of many standard errors is placed by the "
        "grid, not moved by the noise), their difference (positive for a softening resonance, which jumps up "
        "at a higher frequency than it jumps down), and the area between the two curves, the integral of "
        "(Y_down - Y_up) dX by trapezoids of each branch over the range both span. The area's error holds the "
        "errors of Y propagated through the trapezoids and, for each jump, its height times half its bracket: "
        "where in the bracket the curve steps the grid does not say. On the demo's packing (N = 700, p = 0.005, A = "
        "0.025) the grid of 0.001 puts both jumps in one bracket (0.0005 +- 0.0011 apart); a second sweep of ten "
        "steps across each bracket (bench/refine) places them at 0.01875 +- 0.00005 (up) and 0.0181 +- "
        "0.0001 (down): a hysteresis of 0.00065 +- 0.00011, 3.5% of omega0."}},
      gr::columns_section("Columns", "With --peak, one row per branch:", gr::peak_columns()),
      gr::columns_section("Columns at the peak",
                          "With --peak, after the copied columns and branch, where the input has them (gr-spectrum's "
                          "table), each at omega0, interpolated linearly between the two frequencies about it (at a "
                          "measured frequency, its own value; nan where no peak was read):",
                          gr::at_peak_columns()),
      gr::columns_section("Columns with --hysteresis", "One row:", gr::hysteresis_columns()),
      gr::columns_section("Columns with --jumps", "The input's columns, and:", {gr::jump_column()}),
      gr::columns_section("Columns with --power-law", "One row:", gr::power_law_columns())};
  t.examples = {{"gr-spectrum sweep.h5 | gr-fit --peak", "omega_0 of a sweep, as the paper reads it."},
                {"gr-spectrum sweep.h5 | gr-fit --peak --readout lorentzian --y-err none",
                 "The split Lorentzian fitted to every point alike."},
                {"gr-spectrum updown.h5 | gr-fit --hysteresis", "Where the two branches jump, and the area between them."},
                {"gr-contacts sweep.h5 | gr-fit --jumps --y z_mean", "Where <Z_c> jumps."},
                {"gr-fit --power-law --x p --y omega0 fits.tsv", "The exponent of omega_0 ~ p^beta."},
                {"gr-fit --peak --no-fit nan eta.tsv -o peak.tsv", "A row of nan where the sweep holds no peak."}};
  t.see_also = {"gr-spectrum(1)", "gr-drive(1)", "gr-contacts(1)"};
  return t;
}

gr::Table read_tables(const std::vector<std::string>& inputs, const std::string& tool) {
  gr::Table all;
  for (const auto& path : inputs) {
    gr::Table t = gr::read_table(path, tool);
    if (all.columns.empty()) {
      all.columns = t.columns;
      all.units = t.units;
    } else if (t.columns != all.columns) {
      throw gr::data_error(path, "names other columns than the first table");
    }
    all.add_history(t.history);
    for (auto& row : t.rows) all.rows.push_back(std::move(row));
  }
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  const gr::ToolSpec tool = spec();
  return gr::run_tool(tool, argc, argv, [&](const gr::Args& args) {
    const gr::FitSettings settings = gr::fit_settings(args);
    const std::vector<std::string>& inputs = settings.inputs;
    const std::string source = inputs.size() == 1 ? (inputs[0] == "-" ? "standard input" : inputs[0]) : "input";
    const gr::Table in = read_tables(inputs, tool.name);

    gr::FitResult fit = gr::fit_table(in, settings, source, [&](const std::string& what) {
      if (!settings.quiet) std::cerr << tool.name << ": " << source << ": " << what << "\n";
    });

    std::vector<gr::OutputFile> files;
    fit.table.add_history(in.history);
    fit.table.add_history({gr::history_line(tool, args)});
    fit.table.add_history(fit.notes);
    files.push_back({settings.output, gr::format_tsv(fit.table), false});
    if (!settings.curve.empty()) {
      fit.curve.add_history(in.history);
      fit.curve.add_history({gr::history_line(tool, args)});
      files.push_back({settings.curve, gr::format_tsv(fit.curve), false});
    }
    gr::write_outputs(files);
  });
}
