// The branches of a sweep kept apart in its tables: a frequency measured on
// the way up and on the way down is two rows, told apart by the column
// branch (record_columns.hpp), never merged or taken for a duplicate.
#pragma once
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "model/drive_record.hpp"
#include "table/tsv.hpp"

namespace gr {

// The frequencies of the records a table is made of, each (branch, omega)
// once: a record given twice, or two sweeps that measured one frequency on
// one branch, is refused (data_error naming both inputs). Tables of several
// records must not hold two rows a reader cannot tell apart.
class FrequencySet {
 public:
  void add(const DriveRecord& r, const std::string& source);

 private:
  std::map<std::pair<int, double>, std::string> seen_;
};

// Orders the rows of a table with columns omega and branch: the up branch
// first, then the down branch, each by omega (a table without a branch
// column by omega alone).
void sort_by_branch(Table& t);

// The name of a branch value ("up", "down") for messages.
std::string branch_name(int branch);

// A table's rows split by branch, up first: one table per branch present,
// with every column of t (a table without a branch column is one branch).
// Throws data_error naming source for a branch that is neither 1 nor -1.
std::vector<Table> split_branches(const Table& t, const std::string& source);

}  // namespace gr
