#include "cli/record_tool.hpp"

#include <iostream>

#include "base/error.hpp"

namespace gr {

OptionSpec allow_incomplete_option() {
  return {"allow-incomplete", 0, OptionKind::flag, "", "",
          "Read the checkpoint of an interrupted sweep (an incomplete record) too; without it such a record is "
          "an error.",
          Bound::none};
}

OptionSpec mix_option() {
  return {"mix", 0, OptionKind::flag, "", "",
          "Read records of different sweeps (another mode, amplitude, load p, packing or protocol) as one table; "
          "without it that is an error.",
          Bound::none};
}

DriveRecord SweepRecords::read(const H5File& file) {
  DriveRecord r = record_of(file, args_.flag("allow-incomplete"));
  if (!r.complete && !args_.flag("quiet"))
    std::cerr << tool_ << ": " << file.source() << ": incomplete record (an interrupted sweep), " << r.sweep.size()
              << " frequencies\n";
  if (!have_first_) {
    first_ = r;
    first_.sweep.clear();
    have_first_ = true;
  } else if (!args_.flag("mix")) {
    const std::string why = mismatch(first_, r);
    if (!why.empty()) throw data_error(file.source(), why + ": not the same sweep (--mix reads them together anyway)");
  }
  return r;
}

}  // namespace gr
