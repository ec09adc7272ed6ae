// Ensembles over packings: one table made the same way from each of K
// packings (a member each: one row, or one row per value of a key), and the
// mean of one of its columns over the members with its standard error.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "table/tsv.hpp"

namespace gr {

// Over the finite values only: mean, sample standard deviation (K - 1) and
// standard error sd / sqrt(K); sd and sem are nan for fewer than two.
// With the members' own standard errors (errors, one per value; empty:
// none), own = sqrt(sum of their squares) / K over the same members, nan if
// one is not finite, and err = sem and own in quadrature: the standard
// error of the mean when each member is itself a measurement with an
// error, which the spread of K members need not show (K packings read at
// one grid point have sd = 0). err is nan without errors or for fewer
// than two members.
struct EnsembleStats {
  double mean, sd, sem;
  size_t members;  // finite values
  double own = NAN, err = NAN;
};
EnsembleStats ensemble_stats(const std::vector<double>& values, const std::vector<double>& errors = {});

struct Member {
  std::string source;  // file name, for messages
  std::string label;   // e.g. the packing's seed
  Table table;         // one row, or one per key value
};

// Members are the same table from K packings: one row each, or with a key
// column `by` (p, say) the same rows, one per value of the key in the same
// order, each row its own group. Checked as below.

// The members on the columns they all have, in the first member's order
// (tables of fits carry the columns that are constant over their rows,
// which need not be the same in every packing); data_error naming the
// member that lacks one of the columns `required` ("" stands for none). The
// functions below take members on common columns.
std::vector<Member> on_common_columns(const std::vector<Member>& members, const std::vector<std::string>& required);

// Each member a packing of its own: usage_error for a label given twice
// (compared as numbers, so 1 and 1.0 are one), data_error for a file given
// twice (by name or through a link) or a copy of another member's table
// (the same rows and the same, non-empty, history, which names the
// packing), either of which would count one packing twice in every mean.
void check_distinct(const std::vector<Member>& members);

// The statistics of column `of` over the members, one per row (group),
// with the members' own errors of it in column `err` ("": none).
std::vector<EnsembleStats> ensemble_stats(const std::vector<Member>& members, const std::string& of,
                                          const std::string& by = "", const std::string& err = "");

// The columns added for column `of` (unit `unit`), OF_mean_err among them
// when with_err (the members' own errors given); `label` names the
// members' column in the rows form.
Columns ensemble_columns(const std::string& of, const std::string& unit, bool with_err = false);

// Every member's rows under the members' common header, then `label` (the
// member's label), then the ensemble columns of the row's group.
// data_error: a member without exactly one row (no key), or whose key values
// differ from the first's (a key), `of` or `by` missing; usage_error: a
// label that is not a number.
Table ensemble_rows(const std::vector<Member>& members, const std::string& of, const std::string& label,
                    const std::string& by = "", const std::string& err = "");
// One row per group: the columns whose value is the same in every member
// (the key; p and A of a sweep, say), then the ensemble columns.
Table ensemble_summary(const std::vector<Member>& members, const std::string& of, const std::string& by = "",
                       const std::string& err = "");

// The members' rows left out of the mean (`of` not finite), as one line
// each: "SOURCE (LABEL-NAME LABEL[, BY VALUE]): OF is nan".
std::vector<std::string> members_left_out(const std::vector<Member>& members, const std::string& of,
                                          const std::string& label, const std::string& by = "");

// What gr-ensemble makes of its members (its option table, tools/gr-ensemble.cpp).
struct EnsembleSettings {
  std::string of;              // the column averaged
  std::string by;              // the key of tables of a row per value, "" none
  std::string err;             // the members' own standard errors of `of`, "" none
  std::string label = "seed";  // the name of the labels' column
  bool summary = false;        // one row per group, not every member's rows
  std::vector<std::string> inputs, labels;  // one label per input
  std::string output = "-";
  bool quiet = false;
};

struct EnsembleResult {
  Table table;                        // without this command's history
  std::vector<std::string> left_out;  // members_left_out's lines
  // One line per group: "OF[ at BY = VALUE] = MEAN +- SEM over N of K packings"
  // (with err: MEAN +- ERR, OF_mean_err).
  std::vector<std::string> stats;
};

// The members, read by the caller, checked (check_distinct), taken on
// their common columns and combined as s says.
EnsembleResult ensemble_of(std::vector<Member> members, const EnsembleSettings& s);

}  // namespace gr
