#include "analysis/fit_modes.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/branches.hpp"
#include "analysis/fit.hpp"
#include "analysis/hysteresis.hpp"
#include "analysis/jumps.hpp"
#include "analysis/strain.hpp"
#include "base/error.hpp"

namespace gr {

namespace {

// What every mode knows of its input.
struct FitInput {
  const Table& in;
  const FitSettings& s;
  const std::string& source;
  const std::function<void(const std::string&)>& say;
  size_t cx, cy;
  std::string ename;                // the error column, "" none
  std::vector<std::string> fitted;  // the columns not copied as labels
  std::vector<Table> branches;
  bool named;                       // whether messages name the branch
};

std::vector<double> nan_row(const Table& t) { return std::vector<double>(t.columns.size(), std::nan("")); }

// Copies the columns of in that label the data set (the same in every row,
// other than the fitted ones) into every row of out.
void copy_labels(const FitInput& d, Table& out) {
  const Table& in = d.in;
  if (in.rows.empty()) return;
  for (size_t c = 0; c < in.columns.size(); ++c) {
    const std::string& name = in.columns[c];
    if (out.has_column(name) || std::find(d.fitted.begin(), d.fitted.end(), name) != d.fitted.end()) continue;
    bool constant = true;
    for (const auto& row : in.rows) constant = constant && row[c] == in.rows[0][c];
    if (constant) out.add_column(name, in.unit_of(c), in.rows[0][c]);
  }
}

void power_law(const FitInput& d, FitResult& r) {
  Table& out = r.table;
  out = Table(power_law_columns());
  std::vector<double> x, y, sigma;
  const size_t ce = d.ename.empty() ? d.cy : d.in.column(d.ename, d.source);
  for (const auto& row : d.in.rows) {
    x.push_back(row[d.cx]);
    y.push_back(row[d.cy]);
    if (!d.ename.empty()) sigma.push_back(row[ce]);
  }
  if (d.s.columns || (x.size() < 3 && d.s.nan_on_no_fit)) {
    out.rows.push_back(nan_row(out));
    if (!d.s.columns) d.say("no power law: " + std::to_string(x.size()) + " points, at least 3 are needed; a row of nan");
  } else {
    const PowerLawFit f = fit_power_law(x, y, sigma, d.source);
    add_power_law_row(out, f);
    const std::string used = errors_used(d.ename, f.weighted, f.chi2_dof, f.points - power_law_parameters);
    r.notes.push_back("errors of gr-fit --power-law: " + used);
    d.say(used);
  }
  copy_labels(d, out);
}

void jumps(const FitInput& d, FitResult& r) {
  Table& out = r.table;
  out.columns = d.in.columns;
  out.units = d.in.units;
  const Column j = jump_column();
  out.columns.push_back(j.name);
  out.units.push_back(j.unit);
  for (const Table& b : d.branches) {
    const SweptCurve c = swept_curve(b, d.s.x, d.s.y, d.ename, d.source);
    std::vector<double> marks(c.x.size(), 0.0);
    for (const Jump& jp : find_jumps(c.x, c.y, c.sigma))
      for (size_t i = jp.at + 1; i <= jp.end; ++i) marks[i] = 1;
    for (size_t i = 0; i < b.rows.size(); ++i) {
      out.rows.push_back(b.rows[i]);
      out.rows.back().push_back(marks[i]);
    }
  }
}

void hysteresis_row(const FitInput& d, FitResult& r) {
  Table& out = r.table;
  out = Table(hysteresis_columns());
  const SweptCurve* up = nullptr;
  const SweptCurve* down = nullptr;
  std::vector<SweptCurve> curves;
  for (const Table& b : d.branches) curves.push_back(swept_curve(b, d.s.x, d.s.y, d.ename, d.source));
  for (const auto& c : curves) (c.direction < 0 ? down : up) = &c;
  if (!up || !down)
    throw data_error(d.source, std::string("has no ") + (up ? "down" : "up") +
                                   " branch: --hysteresis needs both (gr-drive --direction updown)");
  if (d.s.columns) out.rows.push_back(nan_row(out));
  else add_hysteresis_row(out, hysteresis(*up, *down, d.source));
  copy_labels(d, out);
}

void peaks(const FitInput& d, FitResult& r) {
  const Table& in = d.in;
  Table& out = r.table;
  out = Table(peak_columns());
  r.curve = Table({{d.s.x, in.unit_of(d.cx), ""}, {d.s.y, in.unit_of(d.cy), ""}, {"branch", "1", ""}});
  std::vector<double> row_branch;
  const Columns at_peak = at_peak_columns();
  std::vector<std::vector<double>> row_at_peak;  // their values at each row's omega0
  r.notes.push_back("readout of gr-fit --peak: " + readout_name(d.s.readout) + ": " + readout_meaning(d.s.readout));
  for (const Table& b : d.branches) {
    const SweptCurve c = swept_curve(b, d.s.x, d.s.y, d.ename, d.source);
    row_branch.push_back(c.direction);
    row_at_peak.push_back(std::vector<double>(at_peak.size(), std::nan("")));
    const std::string note = d.named ? "branch " + branch_name(c.direction) + ": " : "";
    if (d.s.columns) {
      out.rows.push_back(nan_row(out));
      continue;
    }
    const PeakReadout p = read_peak(c, d.s.readout, d.source);
    if (!p.found) {
      if (!d.s.nan_on_no_fit) throw data_error(d.source, (d.named ? note : "") + p.why);
      out.rows.push_back(nan_row(out));
      d.say(note + "no peak: " + p.why + "; a row of nan (--no-fit nan)");
      r.notes.push_back("gr-fit --peak: " + note + "no peak: " + p.why);
      continue;
    }
    add_peak_row(out, p);
    for (size_t k = 0; k < at_peak.size(); ++k)
      row_at_peak.back()[k] = value_at(b, d.s.x, at_peak[k].name, p.omega0, at_peak[k].name == "phase");
    std::string used = p.errors;
    if (d.s.readout == Readout::lorentzian)
      used = errors_used(d.ename, p.weighted, p.chi2_dof, p.points - peak_parameters) +
             (p.errors.empty() ? "" : "; " + p.errors);
    r.notes.push_back("errors of gr-fit --peak: " + note + used);
    d.say(note + used);
    for (const auto& [u, v] : p.curve) r.curve.rows.push_back({u, v, static_cast<double>(c.direction)});
  }
  copy_labels(d, out);
  if (in.has_column("branch")) {
    out.add_column("branch", "1", 0);
    for (size_t k = 0; k < out.rows.size(); ++k) out.rows[k].back() = row_branch[k];
  }
  // The phase, strain and stress at the peak, where the table has them (gr-spectrum's).
  for (size_t k = 0; k < at_peak.size(); ++k)
    if (in.has_column(at_peak[k].name)) {
      out.add_column(at_peak[k].name, at_peak[k].unit, 0);
      for (size_t row = 0; row < out.rows.size(); ++row) out.rows[row].back() = row_at_peak[row][k];
    }
}

}  // namespace

FitResult fit_table(const Table& in, const FitSettings& s, const std::string& source,
                    const std::function<void(const std::string&)>& say) {
  FitInput d{in, s, source, say, in.column(s.x, source), in.column(s.y, source), "", {}, {}, false};
  d.ename = error_column(in, s.y, s.y_err);
  if (!d.ename.empty()) in.column(d.ename, source);
  d.fitted = {s.x, s.y, d.ename, "branch"};
  for (const Column& c : at_peak_columns()) d.fitted.push_back(c.name);

  d.branches = split_branches(in, source);
  if (s.branch != 0) {
    std::vector<Table> kept;
    for (auto& b : d.branches)
      if (swept_curve(b, s.x, s.y, "", source).direction == s.branch) kept.push_back(std::move(b));
    if (kept.empty()) throw data_error(source, "has no rows of the " + branch_name(s.branch) + " branch");
    d.branches = std::move(kept);
  }
  d.named = d.branches.size() > 1 ||
            (in.has_column("branch") && !in.rows.empty() && swept_curve(d.branches[0], s.x, s.y, "", source).direction < 0);

  FitResult r;
  switch (s.mode) {
    case FitMode::power_law: power_law(d, r); break;
    case FitMode::jumps: jumps(d, r); break;
    case FitMode::hysteresis: hysteresis_row(d, r); break;
    case FitMode::peak: peaks(d, r); break;
  }
  resolve_units(r.table, in.unit_of(d.cx), in.unit_of(d.cy));
  return r;
}

}  // namespace gr
