#include "record_tool.hpp"

#include <iostream>

#include "error.hpp"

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

DriveRecord read_record(const H5File& file, const Args& args, const std::string& tool) {
  DriveRecord r = record_of(file, args.flag("allow-incomplete"));
  if (!r.complete && !args.flag("quiet"))
    std::cerr << tool << ": " << file.source() << ": incomplete record (an interrupted sweep), " << r.sweep.size()
              << " frequencies\n";
  return r;
}

void check_same_sweep(const DriveRecord& first, const DriveRecord& next, const std::string& source, const Args& args) {
  if (args.flag("mix")) return;
  const std::string why = mismatch(first, next);
  if (!why.empty()) throw data_error(source, why + ": not the same sweep (--mix reads them together anyway)");
}

}  // namespace gr
