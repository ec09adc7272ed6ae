// gr-fit: the resonance omega_0 from eta(omega), or a power-law exponent.
#include <cmath>
#include <iostream>

#include "base/byte_stream.hpp"
#include "base/error.hpp"
#include "analysis/fit.hpp"
#include "cli/tool.hpp"
#include "table/tsv.hpp"

namespace {

gr::ToolSpec spec() {
  using gr::Bound;
  using gr::OptionKind;
  gr::ToolSpec t;
  t.name = "gr-fit";
  t.purpose = "fit the resonance peak of eta(omega), or a power law, to a table";
  t.synopsis = "--peak | --power-law [options] [TABLE...] [-o TABLE]";
  t.max_inputs = -1;
  t.description = {
      "gr-fit reads TSV tables (none or - reads standard input; several are joined, and must name the same "
      "columns) and picks two columns by name.",
      "With --peak it finds the resonance of Y (default eta) against X (default omega): around the largest "
      "Y it takes the contiguous points above a quarter of the peak's height over the lowest Y, one point "
      "more on each side, and at least 6 in all, and fits by nonlinear least squares (GSL, trust region) a "
      "split Lorentzian, Y = baseline + height / (1 + u^2) with u = (X - omega0) / h_left below omega0 and "
      "(X - omega0) / h_right above it. The two half widths let a lopsided peak, such as the jump of a "
      "softening resonance swept upward, keep its maximum at omega0; for a symmetric peak they agree. It "
      "writes omega0, width = h_left + h_right (the full width at half height), Q = omega0 / width, each "
      "with its standard error, the two half widths, the height and baseline, the window lo..hi, the number "
      "of points and chi2_dof. A maximum at the first or last "
      "point, or a fit that does not settle inside the window, is an error: the sweep does not resolve a "
      "peak.",
      "With --power-law it fits Y = c X^beta by linear least squares on log Y against log X (GSL) and writes "
      "beta and c with their standard errors, the number of points and chi2_dof.",
      "Both fits weight each point by its error of Y, sigma, when the table has one (--y-err: by default "
      "the column Y_sem or else Y_err, so eta_sem of gr-spectrum for a peak and omega0_err of gr-fit --peak "
      "for a power law of omega0; a power law takes sigma / Y as the error of log Y), and every point fitted "
      "has a finite sigma > 0: weighted least squares, by 1 / sigma^2. The standard errors are then those "
      "the sigmas give (the covariance (J^T W J)^-1, not scaled by the scatter), which cover the truth at "
      "their stated rate when the sigmas are right; chi2_dof, the chi^2 per degree of freedom, says whether "
      "they are: near 1 within about sqrt(2 / dof). Where chi^2 is so large that it has probability below "
      "0.001 with the sigmas right, the points scatter more than their errors say or the model does not "
      "describe them: the errors are then scaled up by sqrt(chi2_dof), to those the scatter about the fit "
      "gives, and gr-fit says so. Otherwise (no such column, as "
      "in tables of older gr-spectrum, or a sigma that is nan or 0, as in gr-modes --response) the fit is "
      "unweighted and the errors come from the scatter of the points about the fit; chi2_dof is nan. Which "
      "errors were used is said on standard error (unless --quiet) and in the history of the output.",
      "Every input column other than X and Y whose value is the same in all rows (say amplitude or p in a "
      "gr-spectrum table) is copied into the output row, after the columns listed below, so that fits of "
      "several sweeps can be joined into a table of omega0 against p or A. Units written X and Y below are "
      "those of the fitted columns (taken from the input's units line).",
      "With --columns no fit is made: the table the fit would write for these inputs is written with nan "
      "in every fitted column (the copied columns keep their values), so that a pipeline can stand it in "
      "for a sweep whose peak cannot be fitted.",
      gr::table_format};
  t.options = {
      {"peak", 0, OptionKind::flag, "", "", "Fit the resonance peak.", Bound::none},
      {"power-law", 0, OptionKind::flag, "", "", "Fit a power law.", Bound::none},
      {"x", 0, OptionKind::text, "", "NAME", "Column of X; default omega with --peak.", Bound::none},
      {"y", 0, OptionKind::text, "", "NAME", "Column of Y; default eta with --peak.", Bound::none},
      {"y-err", 0, OptionKind::text, "", "NAME",
       "Column of the standard errors of Y to weight by; none: unweighted. Default Y_sem, else Y_err, when "
       "the table has it.",
       Bound::none},
      {"curve", 0, OptionKind::text, "", "FILE",
       "With --peak, also write the fitted curve (columns X and Y, 200 points over the fitted window lo..hi) "
       "to FILE, for plotting.",
       Bound::none, gr::FileRole::output},
      {"columns", 0, OptionKind::flag, "", "",
       "Write the table of the fit with a row of nan instead of fitting (see above).", Bound::none},
      gr::output_option("the fitted parameters"),
      gr::quiet_option(),
  };
  t.sections = {gr::columns_section("Columns", "With --peak, one row:", gr::peak_columns()),
                gr::columns_section("Columns with --power-law", "One row:", gr::power_law_columns())};
  t.examples = {{"gr-spectrum sweep.h5 | gr-fit --peak", "omega_0 of a sweep."},
                {"gr-fit --power-law --x p --y omega0 fits.tsv", "The exponent of omega_0 ~ p^beta."},
                {"gr-fit --peak eta.tsv -o peak.tsv || gr-fit --peak --columns eta.tsv -o peak.tsv",
                 "A row of nan where no peak can be fitted."}};
  t.see_also = {"gr-spectrum(1)"};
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
    const bool peak = args.flag("peak");
    if (peak == args.flag("power-law")) throw gr::usage_error("", "give exactly one of --peak and --power-law");
    if (!peak && (!args.has("x") || !args.has("y"))) throw gr::usage_error("--power-law", "needs --x and --y");
    if (!peak && args.has("curve")) throw gr::usage_error("--curve", "goes with --peak");
    const std::string xname = args.has("x") ? args.text("x") : "omega";
    const std::string yname = args.has("y") ? args.text("y") : "eta";
    std::vector<std::string> inputs = args.inputs();
    if (inputs.empty()) inputs.push_back("-");
    const std::string source = inputs.size() == 1 ? (inputs[0] == "-" ? "standard input" : inputs[0]) : "input";

    const bool nan_row = args.flag("columns");
    if (nan_row && args.has("curve")) throw gr::usage_error("--curve", "has no meaning with --columns");

    const gr::Table in = read_tables(inputs, tool.name);
    const size_t cx = in.column(xname, source), cy = in.column(yname, source);
    const std::string ename = gr::error_column(in, yname, args.has("y-err") ? args.text("y-err") : "");
    const size_t ce = ename.empty() ? cy : in.column(ename, source);
    std::vector<double> x, y, sigma;
    for (const auto& row : in.rows) {
      x.push_back(row[cx]);
      y.push_back(row[cy]);
      if (!ename.empty()) sigma.push_back(row[ce]);
    }

    gr::Table out(peak ? gr::peak_columns() : gr::power_law_columns());
    std::vector<gr::OutputFile> files;
    std::string used;  // which errors the fit used
    if (nan_row) {
      out.rows.push_back(std::vector<double>(out.columns.size(), std::nan("")));
    } else if (peak) {
      const gr::PeakFit f = gr::fit_peak(x, y, sigma, source);
      gr::add_peak_row(out, f);
      used = gr::errors_used(ename, f.weighted, f.chi2_dof, f.points - gr::peak_parameters);
      if (args.has("curve")) {
        gr::Table curve({{xname, in.unit_of(cx), ""}, {yname, in.unit_of(cy), ""}});
        for (int k = 0; k < 200; ++k) {
          const double u = f.lo + (f.hi - f.lo) * k / 199.0;
          curve.rows.push_back({u, gr::lorentzian(f, u)});
        }
        curve.add_history(in.history);
        curve.add_history({gr::history_line(tool, args)});
        files.push_back({args.text("curve"), gr::format_tsv(curve), false});
      }
    } else {
      const gr::PowerLawFit f = gr::fit_power_law(x, y, sigma, source);
      gr::add_power_law_row(out, f);
      used = gr::errors_used(ename, f.weighted, f.chi2_dof, f.points - gr::power_law_parameters);
    }
    gr::resolve_units(out, in.unit_of(cx), in.unit_of(cy));
    // Columns that label the data set travel with the fit.
    for (size_t c = 0; c < in.columns.size(); ++c) {
      if (c == cx || c == cy || (!ename.empty() && c == ce) || in.rows.empty() || out.has_column(in.columns[c])) continue;
      bool constant = true;
      for (const auto& row : in.rows) constant = constant && row[c] == in.rows[0][c];
      if (constant) out.add_column(in.columns[c], in.unit_of(c), in.rows[0][c]);
    }
    out.add_history(in.history);
    out.add_history({gr::history_line(tool, args)});
    if (!used.empty()) {
      out.add_history({std::string("errors of ") + tool.name + (peak ? " --peak: " : " --power-law: ") + used});
      if (!args.flag("quiet")) std::cerr << tool.name << ": " << source << ": " << used << "\n";
    }
    files.insert(files.begin(), {args.text("output"), gr::format_tsv(out), false});
    gr::write_outputs(files);
  });
}
