// Tab-separated tables (man pages, FILES): '#' comment lines first (the
// history of the inputs and of this tool, then "# units: name [unit] ..."),
// one plain line of column names, then rows of numbers. pandas
// (read_csv(sep="\t", comment="#")), R (read.delim(comment.char="#")),
// gnuplot (set datafile columnheaders) and awk read it by name.
//
// Each output's columns are defined once, as a list of Column next to the
// code that fills it: the list makes the header, the units line, the man
// page's COLUMNS section (cli/options.hpp columns_section), and places each value of a row
// under its name (Table::add).
#pragma once
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace gr {

// Units are written without spaces: a0 (length), t0 (time), m0 (mass),
// f0 = m0 a0 / t0^2 (force), rad, and 1 for a pure number or a count.
struct Column {
  std::string name;
  std::string unit;
  std::string meaning;  // one line, for the man page
};
using Columns = std::vector<Column>;

// A value placed under the column of its name.
using Cell = std::pair<const char*, double>;

struct Table {
  std::vector<std::string> columns;  // names
  std::vector<std::string> units;    // one per column; "" when not known
  std::vector<std::string> history;  // comment lines, oldest first, without '#'
  std::vector<std::vector<double>> rows;
  bool old_layout = false;           // read from a "# name name ..." header
  size_t block_rows = 0;             // > 0: a blank line after each block of rows (gnuplot's grid scans)

  Table() = default;
  explicit Table(const Columns& layout);

  // Appends a row of every column once, named, in any order; a missing,
  // repeated or unknown name is a programming error (std::logic_error).
  void add(std::initializer_list<Cell> cells);
  // Appends a column holding value in every row.
  void add_column(const std::string& name, const std::string& unit, double value);
  // Appends the columns of other beside these, row by row (an optional set
  // of columns filled apart); a logic_error unless it has as many rows.
  void add_columns(const Table& other);
  // Appends the lines not already in the history, in their order.
  void add_history(const std::vector<std::string>& lines);

  // Index of a column; throws data_error naming source when absent.
  size_t column(const std::string& name, const std::string& source) const;
  bool has_column(const std::string& name) const;
  // The unit of a column, "" when not known.
  std::string unit_of(size_t column) const;
  // Orders the rows by one column, keeping the order of equal values.
  void sort_by(size_t column);
};

// A whole word as a number (strtod's syntax, nan and inf included); false
// when it is not one or lies outside the range of a double. A subnormal
// (1e-320) is a number: what it says, to the precision a double has there.
bool parse_number(const std::string& w, double& v);
// Why parse_number refused w, for a message: "'w' is not a number", or that
// it is too large (beyond 1.8e308) or too small (it would be 0) for a double.
std::string number_refusal(const std::string& w);

std::string format_tsv(const Table& t);
// Parses text; source names it in errors (line numbers included). The first
// layout (no plain header line, the first comment line naming the columns)
// is read too and marked old_layout.
Table parse_tsv(const std::string& text, const std::string& source);
// Reads and parses path ("-": standard input), with a one-line warning on
// standard error, naming tool and path, for the first layout.
Table read_table(const std::string& path, const std::string& tool);
// The same for text already read from source.
Table table_of_text(const std::string& text, const std::string& source, const std::string& tool);

// The layout, in words, for the man page of a tool that writes tables.
extern const char* const table_format;

}  // namespace gr
