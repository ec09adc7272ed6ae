// gr-fit's four modes on a table already read: the peak of each branch, the
// jumps marked, the hysteresis between the branches, a power law; with the
// columns that label the data set copied, so that a test can fit as the
// tool does.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "analysis/readout.hpp"
#include "table/tsv.hpp"

namespace gr {

enum class FitMode { peak, power_law, jumps, hysteresis };

struct FitSettings {
  FitMode mode = FitMode::peak;
  Readout readout = default_readout;  // with FitMode::peak
  std::string x = "omega", y = "eta";
  std::string y_err;         // the column of Y's errors: "" Y_sem or else Y_err, "none" none
  int branch = 0;            // branch_up or branch_down: only its rows; 0 every branch
  bool nan_on_no_fit = false;  // a row of nan where no peak or power law can be fitted
  bool columns = false;      // no fit: the table with nan in every fitted column
  std::string curve;         // where to write the curve read off, "" nowhere
  std::vector<std::string> inputs = {"-"};  // the tables, joined; "-" standard input
  std::string output = "-";
  bool quiet = false;
};

struct FitResult {
  Table table;  // units resolved, without history
  Table curve;  // with FitMode::peak, the curves read off (X, Y, branch); without history
  std::vector<std::string> notes;  // readout and errors used, for the history
};

// Fits table in (read from source) as s says. What the tool says on
// standard error goes to say as it happens (before a later branch fails),
// without the "tool: source: " it is printed after.
FitResult fit_table(const Table& in, const FitSettings& s, const std::string& source,
                    const std::function<void(const std::string&)>& say);

}  // namespace gr
