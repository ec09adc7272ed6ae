#include "ensemble.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "error.hpp"

namespace gr {

EnsembleStats ensemble_stats(const std::vector<double>& values) {
  double sum = 0;
  size_t k = 0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++k;
  const double mean = k ? sum / static_cast<double>(k) : NAN;
  if (k < 2) return {mean, NAN, NAN, k};
  double ss = 0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - mean) * (v - mean);
  const double sd = std::sqrt(ss / static_cast<double>(k - 1));
  return {mean, sd, sd / std::sqrt(static_cast<double>(k)), k};
}

Columns ensemble_columns(const std::string& of, const std::string& unit) {
  return {{of + "_mean", unit, "mean of " + of + " over the packings where it is finite"},
          {of + "_sem", unit, "its standard error over the packings, " + of + "_sd / sqrt(packings); nan for fewer than two"},
          {of + "_sd", unit, "the standard deviation of " + of + " over those packings (K - 1 in the denominator)"},
          {"packings", "1", "the number of packings where " + of + " is finite (a peak was fitted)"}};
}

namespace {

// Checks the members against the first; returns the index of `of`.
size_t check_members(const std::vector<Member>& members, const std::string& of) {
  if (members.empty()) throw usage_error("", "no tables: give one per packing");
  const Table& first = members.front().table;
  for (const auto& m : members) {
    if (m.table.rows.size() != 1)
      throw data_error(m.source, "has " + std::to_string(m.table.rows.size()) +
                                     " rows: an ensemble takes one row per packing");
    if (m.table.columns != first.columns)
      throw data_error(m.source, "its columns differ from those of " + members.front().source);
  }
  return first.column(of, members.front().source);
}

std::vector<double> values_of(const std::vector<Member>& members, size_t column) {
  std::vector<double> v;
  for (const auto& m : members) v.push_back(m.table.rows[0][column]);
  return v;
}

// The table's units (or "") and the histories of every member.
Table with_members(const std::vector<Member>& members) {
  Table t;
  for (const auto& m : members) t.add_history(m.table.history);
  return t;
}

void add_stat_columns(Table& t, const std::string& of, const std::string& unit) {
  for (const auto& c : ensemble_columns(of, unit)) t.columns.push_back(c.name), t.units.push_back(c.unit);
}

void add_stat_values(std::vector<double>& row, const EnsembleStats& s) {
  row.insert(row.end(), {s.mean, s.sem, s.sd, static_cast<double>(s.members)});
}

}  // namespace

EnsembleStats ensemble_stats(const std::vector<Member>& members, const std::string& of) {
  return ensemble_stats(values_of(members, check_members(members, of)));
}

Table ensemble_rows(const std::vector<Member>& members, const std::string& of, const std::string& label) {
  const size_t c = check_members(members, of);
  const Table& first = members.front().table;
  const EnsembleStats s = ensemble_stats(members, of);
  Table t = with_members(members);
  t.columns = first.columns;
  for (size_t k = 0; k < first.columns.size(); ++k) t.units.push_back(first.unit_of(k));
  t.columns.push_back(label);
  t.units.push_back("1");
  add_stat_columns(t, of, first.unit_of(c));
  for (const auto& m : members) {
    char* end = nullptr;
    const double value = std::strtod(m.label.c_str(), &end);
    if (m.label.empty() || *end != '\0') throw usage_error("--labels", "'" + m.label + "' is not a number");
    std::vector<double> row = m.table.rows[0];
    row.push_back(value);
    add_stat_values(row, s);
    t.rows.push_back(row);
  }
  return t;
}

Table ensemble_summary(const std::vector<Member>& members, const std::string& of) {
  const size_t c = check_members(members, of);
  const Table& first = members.front().table;
  Table t = with_members(members);
  std::vector<double> row;
  for (size_t k = 0; k < first.columns.size(); ++k) {
    if (k == c) continue;
    const double v = first.rows[0][k];
    bool same = true;
    for (const auto& m : members) {
      const double w = m.table.rows[0][k];
      same = same && (w == v || (std::isnan(w) && std::isnan(v)));
    }
    if (!same) continue;
    t.columns.push_back(first.columns[k]);
    t.units.push_back(first.unit_of(k));
    row.push_back(v);
  }
  add_stat_columns(t, of, first.unit_of(c));
  add_stat_values(row, ensemble_stats(members, of));
  t.rows.push_back(row);
  return t;
}

std::vector<std::string> members_left_out(const std::vector<Member>& members, const std::string& of,
                                          const std::string& label) {
  const size_t c = check_members(members, of);
  std::vector<std::string> lines;
  for (const auto& m : members) {
    const double v = m.table.rows[0][c];
    if (std::isfinite(v)) continue;
    std::ostringstream s;
    s << m.source << " (" << label << " " << m.label << "): " << of << " is " << (std::isnan(v) ? "nan" : "not finite");
    lines.push_back(s.str());
  }
  return lines;
}

}  // namespace gr
