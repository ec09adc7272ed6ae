#include "analysis/ensemble.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "base/byte_stream.hpp"
#include "base/error.hpp"

namespace gr {

EnsembleStats ensemble_stats(const std::vector<double>& values, const std::vector<double>& errors) {
  if (!errors.empty() && errors.size() != values.size()) throw std::logic_error("ensemble errors not one per value");
  double sum = 0, own2 = 0;
  size_t k = 0;
  for (size_t i = 0; i < values.size(); ++i)
    if (std::isfinite(values[i])) sum += values[i], own2 += errors.empty() ? NAN : errors[i] * errors[i], ++k;
  const double mean = k ? sum / static_cast<double>(k) : NAN;
  if (k < 2) return {mean, NAN, NAN, k};
  double ss = 0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - mean) * (v - mean);
  const double n = static_cast<double>(k), sd = std::sqrt(ss / (n - 1)), sem = sd / std::sqrt(n);
  const double own = std::sqrt(own2) / n;  // nan when an error is not finite (or none was given)
  return {mean, sd, sem, k, own, std::hypot(sem, own)};
}

Columns ensemble_columns(const std::string& of, const std::string& unit, bool with_err) {
  Columns c = {{of + "_mean", unit, "mean of " + of + " over the packings where it is finite"},
               {of + "_sem", unit, "its standard error over the packings, " + of + "_sd / sqrt(packings); nan for fewer than two"}};
  if (with_err)
    c.push_back({of + "_mean_err", unit,
                 "the standard error of " + of + "_mean with the packings' own errors (--err): " + of +
                     "_sem and sqrt(sum of their squares) / packings in quadrature; nan for fewer than two"});
  c.push_back({of + "_sd", unit, "the standard deviation of " + of + " over those packings (K - 1 in the denominator)"});
  c.push_back({"packings", "1", "the number of packings where " + of + " is finite (a peak was fitted)"});
  return c;
}

namespace {

// Checks the members against the first; returns the index of `of`. Without
// a key (by empty) every member has one row; with one, the same rows: the
// same values of column `by`, in the same order.
size_t check_members(const std::vector<Member>& members, const std::string& of, const std::string& by) {
  if (members.empty()) throw usage_error("", "no tables: give one per packing");
  const Table& first = members.front().table;
  for (const auto& m : members) {
    if (m.table.columns != first.columns) throw std::logic_error("ensemble members not on common columns");
    if (by.empty() && m.table.rows.size() != 1)
      throw data_error(m.source, "has " + std::to_string(m.table.rows.size()) +
                                     " rows: an ensemble takes one row per packing (or --by, a row per key)");
  }
  const size_t c = first.column(of, members.front().source);
  if (by.empty()) return c;
  const size_t key = first.column(by, members.front().source);
  if (first.rows.empty()) throw data_error(members.front().source, "has no rows");
  for (const auto& m : members) {
    bool same = m.table.rows.size() == first.rows.size();
    for (size_t r = 0; same && r < first.rows.size(); ++r) same = m.table.rows[r][key] == first.rows[r][key];
    if (!same)
      throw data_error(m.source, "its " + by + " values differ from those of " + members.front().source +
                                     ": each packing needs a row for every " + by + ", in the same order");
  }
  return c;
}

std::vector<double> values_of(const std::vector<Member>& members, size_t column, size_t row) {
  std::vector<double> v;
  for (const auto& m : members) v.push_back(m.table.rows[row][column]);
  return v;
}

// The members' own errors: column err of each, "" none.
std::vector<double> errors_of(const std::vector<Member>& members, const std::string& err, size_t row) {
  if (err.empty()) return {};
  return values_of(members, members.front().table.column(err, members.front().source), row);
}

// The table's units (or "") and the histories of every member.
Table with_members(const std::vector<Member>& members) {
  Table t;
  for (const auto& m : members) t.add_history(m.table.history);
  return t;
}

void add_stat_columns(Table& t, const std::string& of, const std::string& unit, bool with_err) {
  for (const auto& c : ensemble_columns(of, unit, with_err)) t.columns.push_back(c.name), t.units.push_back(c.unit);
}

void add_stat_values(std::vector<double>& row, const EnsembleStats& s, bool with_err) {
  row.insert(row.end(), {s.mean, s.sem});
  if (with_err) row.push_back(s.err);
  row.insert(row.end(), {s.sd, static_cast<double>(s.members)});
}

}  // namespace

std::vector<Member> on_common_columns(const std::vector<Member>& members, const std::vector<std::string>& required) {
  if (members.empty()) return members;
  for (const auto& m : members)
    for (const auto& name : required)
      if (!name.empty()) m.table.column(name, m.source);
  std::vector<std::string> common;
  for (const auto& name : members.front().table.columns) {
    bool everywhere = true;
    for (const auto& m : members) everywhere = everywhere && m.table.has_column(name);
    if (everywhere) common.push_back(name);
  }
  std::vector<Member> out;
  for (const auto& m : members) {
    Member p{m.source, m.label, Table()};
    p.table.history = m.table.history;
    std::vector<size_t> index;
    for (const auto& name : common) index.push_back(m.table.column(name, m.source));
    for (size_t k : index) p.table.columns.push_back(m.table.columns[k]), p.table.units.push_back(m.table.unit_of(k));
    for (const auto& row : m.table.rows) {
      std::vector<double> r;
      for (size_t k : index) r.push_back(row[k]);
      p.table.rows.push_back(r);
    }
    out.push_back(p);
  }
  return out;
}

void check_distinct(const std::vector<Member>& members) {
  for (size_t a = 0; a < members.size(); ++a)
    for (size_t b = a + 1; b < members.size(); ++b) {
      const Member &first = members[a], &second = members[b];
      char* end_a = nullptr;
      char* end_b = nullptr;
      const double la = std::strtod(first.label.c_str(), &end_a), lb = std::strtod(second.label.c_str(), &end_b);
      if (first.label == second.label || (*end_a == '\0' && *end_b == '\0' && !first.label.empty() && la == lb))
        throw usage_error("--labels", "'" + second.label + "' is given twice (tables " + std::to_string(a + 1) + " and " +
                                          std::to_string(b + 1) + "): each packing needs its own label");
      if (first.source == second.source || same_file(first.source, second.source))
        throw data_error(second.source, first.source == second.source
                                            ? std::string("is given twice: one packing would count twice in the mean")
                                            : "names the same file as " + first.source +
                                                  ": one packing would count twice in the mean");
      // A copy: the same rows and the same history, which names the packing
      // (a table without one, a hand-made one or a count, may repeat another's).
      const Table &ta = first.table, &tb = second.table;
      if (!ta.history.empty() && ta.columns == tb.columns && ta.history == tb.history && ta.rows.size() == tb.rows.size()) {
        bool same = true;
        for (size_t r = 0; same && r < ta.rows.size(); ++r)
          for (size_t c = 0; same && c < ta.rows[r].size(); ++c) {
            const double x = ta.rows[r][c], y = tb.rows[r][c];
            same = x == y || (std::isnan(x) && std::isnan(y));
          }
        if (same)
          throw data_error(second.source, "is the same table as " + first.source +
                                              " (the same history and rows): one packing would count twice in the mean");
      }
    }
}

std::vector<EnsembleStats> ensemble_stats(const std::vector<Member>& members, const std::string& of,
                                          const std::string& by, const std::string& err) {
  const size_t c = check_members(members, of, by);
  std::vector<EnsembleStats> groups;
  for (size_t r = 0; r < members.front().table.rows.size(); ++r)
    groups.push_back(ensemble_stats(values_of(members, c, r), errors_of(members, err, r)));
  return groups;
}

Table ensemble_rows(const std::vector<Member>& members, const std::string& of, const std::string& label,
                    const std::string& by, const std::string& err) {
  const size_t c = check_members(members, of, by);
  const Table& first = members.front().table;
  const std::vector<EnsembleStats> groups = ensemble_stats(members, of, by, err);
  Table t = with_members(members);
  t.columns = first.columns;
  for (size_t k = 0; k < first.columns.size(); ++k) t.units.push_back(first.unit_of(k));
  t.columns.push_back(label);
  t.units.push_back("1");
  add_stat_columns(t, of, first.unit_of(c), !err.empty());
  for (const auto& m : members) {
    char* end = nullptr;
    const double value = std::strtod(m.label.c_str(), &end);
    if (m.label.empty() || *end != '\0') throw usage_error("--labels", "'" + m.label + "' is not a number");
    for (size_t r = 0; r < m.table.rows.size(); ++r) {
      std::vector<double> row = m.table.rows[r];
      row.push_back(value);
      add_stat_values(row, groups[r], !err.empty());
      t.rows.push_back(row);
    }
  }
  return t;
}

Table ensemble_summary(const std::vector<Member>& members, const std::string& of, const std::string& by,
                       const std::string& err) {
  const size_t c = check_members(members, of, by);
  const Table& first = members.front().table;
  const std::vector<EnsembleStats> groups = ensemble_stats(members, of, by, err);
  Table t = with_members(members);
  // The columns common to every member in every row (the key among them).
  std::vector<size_t> common;
  for (size_t k = 0; k < first.columns.size(); ++k) {
    bool same = k != c;
    for (size_t r = 0; same && r < first.rows.size(); ++r)
      for (const auto& m : members) {
        const double v = first.rows[r][k], w = m.table.rows[r][k];
        same = same && (w == v || (std::isnan(w) && std::isnan(v)));
      }
    if (!same) continue;
    common.push_back(k);
    t.columns.push_back(first.columns[k]);
    t.units.push_back(first.unit_of(k));
  }
  add_stat_columns(t, of, first.unit_of(c), !err.empty());
  for (size_t r = 0; r < first.rows.size(); ++r) {
    std::vector<double> row;
    for (size_t k : common) row.push_back(first.rows[r][k]);
    add_stat_values(row, groups[r], !err.empty());
    t.rows.push_back(row);
  }
  return t;
}

std::vector<std::string> members_left_out(const std::vector<Member>& members, const std::string& of,
                                          const std::string& label, const std::string& by) {
  const size_t c = check_members(members, of, by);
  const size_t key = by.empty() ? 0 : members.front().table.column(by, members.front().source);
  std::vector<std::string> lines;
  for (const auto& m : members)
    for (size_t r = 0; r < m.table.rows.size(); ++r) {
      const double v = m.table.rows[r][c];
      if (std::isfinite(v)) continue;
      std::ostringstream s;
      s << m.source << " (" << label << " " << m.label;
      if (!by.empty()) s << ", " << by << " " << m.table.rows[r][key];
      s << "): " << of << " is " << (std::isnan(v) ? "nan" : "not finite");
      lines.push_back(s.str());
    }
  return lines;
}

EnsembleResult ensemble_of(std::vector<Member> members, const EnsembleSettings& s) {
  check_distinct(members);
  members = on_common_columns(members, {s.of, s.by, s.err});
  EnsembleResult r;
  r.table = s.summary ? ensemble_summary(members, s.of, s.by, s.err) : ensemble_rows(members, s.of, s.label, s.by, s.err);
  r.left_out = members_left_out(members, s.of, s.label, s.by);
  const Table& first = members.front().table;
  const std::vector<EnsembleStats> groups = ensemble_stats(members, s.of, s.by, s.err);
  for (size_t g = 0; g < groups.size(); ++g) {
    char where[64] = "", line[512];
    if (!s.by.empty()) std::snprintf(where, sizeof where, " at %s = %.6g", s.by.c_str(), first.rows[g][first.column(s.by, "")]);
    std::snprintf(line, sizeof line, "%s%s = %.6g +- %.2g over %zu of %zu packings", s.of.c_str(), where, groups[g].mean,
                  s.err.empty() ? groups[g].sem : groups[g].err, groups[g].members, members.size());
    r.stats.push_back(line);
  }
  return r;
}

}  // namespace gr
