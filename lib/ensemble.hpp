// Ensembles over packings: one table made the same way from each of K
// packings (a member each, one row), and the mean of one of its columns over
// the members with its standard error.
#pragma once
#include <string>
#include <vector>

#include "tsv.hpp"

namespace gr {

// Over the finite values only: mean, sample standard deviation (K - 1) and
// standard error sd / sqrt(K); sd and sem are nan for fewer than two.
struct EnsembleStats {
  double mean, sd, sem;
  size_t members;  // finite values
};
EnsembleStats ensemble_stats(const std::vector<double>& values);

struct Member {
  std::string source;  // file name, for messages
  std::string label;   // e.g. the packing's seed
  Table table;         // one row
};

// The statistics of column `of` over the members (checked as below).
EnsembleStats ensemble_stats(const std::vector<Member>& members, const std::string& of);

// The columns added for column `of` (unit `unit`); `label` names the
// members' column in the rows form.
Columns ensemble_columns(const std::string& of, const std::string& unit);

// Every member's row under the members' common header, then `label` (the
// member's label), then the ensemble columns, the same in every row.
// data_error: a member without exactly one row, headers that differ, `of`
// missing, or a label that is not a number.
Table ensemble_rows(const std::vector<Member>& members, const std::string& of, const std::string& label);
// One row: the columns whose value is the same in every member (p and A of
// a sweep, say), then the ensemble columns.
Table ensemble_summary(const std::vector<Member>& members, const std::string& of);

// The members left out of the mean (`of` not finite), as one line each:
// "SOURCE (LABEL-NAME LABEL): OF is nan".
std::vector<std::string> members_left_out(const std::vector<Member>& members, const std::string& of,
                                          const std::string& label);

}  // namespace gr
