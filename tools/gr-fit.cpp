// gr-fit: the resonance omega_0 from eta(omega), or a power-law exponent.
#include <cmath>

#include "byte_stream.hpp"
#include "error.hpp"
#include "fit.hpp"
#include "tool.hpp"
#include "tsv.hpp"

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
      "with its standard error (from the scatter of the points about the fit), the two half widths, the "
      "height and baseline, the window lo..hi and the number of points. A maximum at the first or last "
      "point, or a fit that does not settle inside the window, is an error: the sweep does not resolve a "
      "peak.",
      "With --power-law it fits Y = c X^beta by linear least squares on log Y against log X and writes beta "
      "and c with their standard errors and the number of points.",
      "Every input column other than X and Y whose value is the same in all rows (say amplitude or p in a "
      "gr-spectrum table) is copied into the output row, so that fits of several sweeps can be joined into "
      "a table of omega0 against p or A."};
  t.options = {
      {"peak", 0, OptionKind::flag, "", "", "Fit the resonance peak.", Bound::none},
      {"power-law", 0, OptionKind::flag, "", "", "Fit a power law.", Bound::none},
      {"x", 0, OptionKind::text, "", "NAME", "Column of X; default omega with --peak.", Bound::none},
      {"y", 0, OptionKind::text, "", "NAME", "Column of Y; default eta with --peak.", Bound::none},
      {"curve", 0, OptionKind::text, "", "FILE",
       "With --peak, also write the fitted curve (columns X and Y, 200 points over the fitted window lo..hi) "
       "to FILE, for plotting.",
       Bound::none, gr::FileRole::output},
      gr::output_option("the fitted parameters"),
  };
  t.examples = {{"gr-spectrum sweep.h5 | gr-fit --peak", "omega_0 of a sweep."},
                {"gr-fit --power-law --x p --y omega0 fits.tsv", "The exponent of omega_0 ~ p^beta."}};
  t.see_also = {"gr-spectrum(1)"};
  return t;
}

gr::Table read_tables(const std::vector<std::string>& inputs) {
  gr::Table all;
  for (const auto& path : inputs) {
    gr::Table t = gr::parse_tsv(gr::read_all(path), path == "-" ? "standard input" : path);
    if (all.columns.empty()) all.columns = t.columns;
    else if (t.columns != all.columns) throw gr::data_error(path, "names other columns than the first table");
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

    const gr::Table in = read_tables(inputs);
    const size_t cx = in.column(xname, source), cy = in.column(yname, source);
    std::vector<double> x, y;
    for (const auto& row : in.rows) {
      x.push_back(row[cx]);
      y.push_back(row[cy]);
    }

    gr::Table out;
    std::vector<gr::OutputFile> files;
    if (peak) {
      const gr::PeakFit f = gr::fit_peak(x, y, source);
      out.columns = {"omega0", "omega0_err", "width", "width_err", "Q",    "Q_err", "half_left",
                     "half_right", "height", "baseline", "lo", "hi", "points"};
      out.rows.push_back({f.omega0, f.omega0_err, f.width, f.width_err, f.q, f.q_err, f.half_left, f.half_right,
                          f.height, f.baseline, f.lo, f.hi, static_cast<double>(f.points)});
      if (args.has("curve")) {
        gr::Table curve;
        curve.columns = {xname, yname};
        for (int k = 0; k < 200; ++k) {
          const double u = f.lo + (f.hi - f.lo) * k / 199.0;
          curve.rows.push_back({u, gr::lorentzian(f, u)});
        }
        files.push_back({args.text("curve"), gr::format_tsv(curve), false});
      }
    } else {
      const gr::PowerLawFit f = gr::fit_power_law(x, y, source);
      out.columns = {"beta", "beta_err", "c", "c_err", "points"};
      out.rows.push_back({f.beta, f.beta_err, f.c, f.c_err, static_cast<double>(f.points)});
    }
    // Columns that label the data set travel with the fit.
    for (size_t c = 0; c < in.columns.size(); ++c) {
      if (c == cx || c == cy || in.rows.empty()) continue;
      bool constant = true;
      for (const auto& row : in.rows) constant = constant && row[c] == in.rows[0][c];
      if (constant) {
        out.columns.push_back(in.columns[c]);
        out.rows[0].push_back(in.rows[0][c]);
      }
    }
    files.insert(files.begin(), {args.text("output"), gr::format_tsv(out), false});
    gr::write_outputs(files);
  });
}
