// gr-nrus' tables from its input tables: the rows gathered (one branch,
// one load), the reference chosen, the shifts and the fits, so that the
// tool's main only reads its options, calls nrus_tables and writes.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "table/tsv.hpp"

namespace gr {

struct NrusSettings {
  int branch = 0;  // branch_up or branch_down: only its rows; 0 every row, of one branch
  std::optional<std::string> reference;     // the table whose first row is omega0_ref; none: the smallest amplitude's
  std::vector<std::string> inputs = {"-"};  // the tables of resonances, "-" standard input
  std::string output = "-";
  std::optional<std::string> fit;  // where the fits go; none: no fits
  bool quiet = false;
};

struct NrusTables {
  Table shifts;              // one row per amplitude, with the inputs' history
  std::optional<Table> fit;  // with s.fit: the fits' row, with the same history
};

// The tables of s.inputs (read_table with tool's name); say gets, as it
// happens, what the tool says on standard error without its "tool: ": a
// row without omega0, a fit without slope. data_error for rows of both
// branches or of different p, fewer than 2 resonances, a reference
// without rows or a positive omega0.
NrusTables nrus_tables(const NrusSettings& s, const std::string& tool,
                       const std::function<void(const std::string&)>& say);

}  // namespace gr
