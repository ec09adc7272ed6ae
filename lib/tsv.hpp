// Tab-separated tables: a first line "# name name ...", then rows of numbers
// (DESIGN.md 3). Columns are found by name.
#pragma once
#include <string>
#include <vector>

namespace gr {

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  // Index of a column; throws data_error naming source when absent.
  size_t column(const std::string& name, const std::string& source) const;
  bool has_column(const std::string& name) const;
  // Orders the rows by one column, keeping the order of equal values.
  void sort_by(size_t column);
};

std::string format_tsv(const Table& t);
// Parses text; source names it in errors (line numbers included).
Table parse_tsv(const std::string& text, const std::string& source);

}  // namespace gr
