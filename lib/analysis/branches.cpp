#include "analysis/branches.hpp"

#include <algorithm>

#include "base/error.hpp"

namespace gr {

void FrequencySet::add(const DriveRecord& r, const std::string& source) {
  for (const auto& f : r.sweep) {
    const auto [it, fresh] = seen_.insert({{f.branch, f.omega}, source});
    if (!fresh)
      throw data_error(source, "omega = " + message_number(f.omega) + " on the " + branch_name(f.branch) +
                                   " branch is measured twice (in " + it->second + " and in " + source +
                                   "): a record given twice? A table holds each frequency of a branch once");
  }
}

std::string branch_name(int branch) { return branch == branch_down ? "down" : "up"; }

void sort_by_branch(Table& t) {
  const size_t w = t.column("omega", "");
  if (!t.has_column("branch")) return t.sort_by(w);
  const size_t b = t.column("branch", "");
  std::stable_sort(t.rows.begin(), t.rows.end(), [&](const std::vector<double>& x, const std::vector<double>& y) {
    return x[b] != y[b] ? x[b] > y[b] : x[w] < y[w];
  });
}

std::vector<Table> split_branches(const Table& t, const std::string& source) {
  if (!t.has_column("branch")) return {t};
  const size_t b = t.column("branch", source);
  std::vector<Table> parts;
  for (int branch : {branch_up, branch_down}) {
    Table part = t;
    part.rows.clear();
    for (const auto& row : t.rows)
      if (row[b] == branch) part.rows.push_back(row);
    if (!part.rows.empty()) parts.push_back(std::move(part));
  }
  for (const auto& row : t.rows)
    if (row[b] != branch_up && row[b] != branch_down)
      throw data_error(source, "branch " + message_number(row[b]) + " is neither 1 (up) nor -1 (down)");
  if (parts.empty()) parts.push_back(t);  // no rows: one empty branch
  return parts;
}

}  // namespace gr
