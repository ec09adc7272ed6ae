#include "analysis/nrus_table.hpp"

#include <cmath>
#include <sstream>

#include "analysis/nrus.hpp"
#include "analysis/record_columns.hpp"
#include "base/error.hpp"

namespace gr {

namespace {

// A column's value in row r of t, or nan where t has no such column.
double value(const Table& t, const std::vector<double>& row, const std::string& name) {
  return t.has_column(name) ? row[t.column(name, "")] : std::nan("");
}

}  // namespace

NrusTables nrus_tables(const NrusSettings& s, const std::string& tool,
                       const std::function<void(const std::string&)>& say) {
  std::vector<NrusInput> rows;
  std::vector<std::string> history;
  double p = std::nan("");
  bool p_shared = true, first = true;
  int branch_seen = 0;
  for (const std::string& path : s.inputs) {
    const std::string source = path == "-" ? "standard input" : path;
    const Table t = read_table(path, tool);
    for (const char* name : {"amplitude", "omega0", "omega0_err", "epsilon"}) t.column(name, source);
    for (const auto& row : t.rows) {
      const double b = value(t, row, "branch");
      if (s.branch != 0 && b != s.branch) continue;
      if (s.branch == 0 && std::isfinite(b)) {
        if (branch_seen != 0 && b != branch_seen)
          throw data_error(source, "holds rows of both branches: give --branch up or down");
        branch_seen = static_cast<int>(b);
      }
      const double rp = value(t, row, "p");
      if (first) p = rp;
      else if (!(rp == p || (std::isnan(rp) && std::isnan(p)))) p_shared = false;
      first = false;
      NrusInput in{value(t, row, "amplitude"), value(t, row, "epsilon"), value(t, row, "stress"),
                   value(t, row, "omega0"), value(t, row, "omega0_err")};
      if (!std::isfinite(in.omega0)) {
        std::ostringstream said;  // the amplitude as the stream writes it, as the tool always wrote it
        said << source << ": A = " << in.amplitude << ": no omega0; a row of nan";
        say(said.str());
        history.push_back(tool + ": " + source + ": A = " + message_number(in.amplitude) + ": no omega0; a row of nan");
      }
      rows.push_back(in);
    }
    for (const auto& h : t.history) history.push_back(h);
  }
  if (!p_shared) throw data_error("input", "rows of different p: one packing at one load at a time");
  size_t finite = 0;
  const NrusInput* smallest = nullptr;
  for (const auto& r : rows)
    if (std::isfinite(r.omega0)) {
      ++finite;
      if (!smallest || r.amplitude < smallest->amplitude) smallest = &r;
    }
  if (finite < 2) throw data_error("input", std::to_string(finite) + " rows with omega0: at least 2 are needed");

  NrusReference ref;
  if (!s.reference) {
    ref.omega0 = smallest->omega0;
    ref.omega0_err = smallest->omega0_err;
    ref.epsilon = smallest->epsilon;
  } else {
    const std::string& reference = *s.reference;
    const Table t = read_table(reference, tool);
    if (t.rows.empty()) throw data_error(reference, "has no rows");
    ref.omega0 = t.rows[0][t.column("omega0", reference)];
    ref.omega0_err = value(t, t.rows[0], "omega0_err");
    ref.epsilon = value(t, t.rows[0], "epsilon");
    ref.from_rows = false;
    if (!(ref.omega0 > 0)) throw data_error(reference, "its omega0 is not a positive number");
    for (const auto& h : t.history) history.push_back(h);
  }
  const std::vector<NrusPoint> points = nrus_points(rows, ref);
  NrusTables out{Table(nrus_point_columns()), std::nullopt};
  add_nrus_points(out.shifts, points);
  if (s.fit) {
    const NrusFit f = nrus_fit(points, ref);
    if (!f.why.empty()) say("no slope: " + f.why);
    Table fit(nrus_fit_columns());
    add_nrus_fit_row(fit, f, ref);
    if (std::isfinite(p)) fit.add_column("p", load_column().unit, p);
    fit.add_history(history);
    out.fit = fit;
  }
  if (std::isfinite(p)) out.shifts.add_column("p", load_column().unit, p);
  out.shifts.add_history(history);
  return out;
}

}  // namespace gr
