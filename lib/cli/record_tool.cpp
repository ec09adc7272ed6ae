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

ManSection record_checks_section() {
  return {"Checks on read",
          {"Every record is checked as it is read and refused (exit 1, one line naming the record and the fault) "
           "unless it is what gr-drive(1) writes (gr-record(5)): its layout and counts; every dataset stored under "
           "its Fletcher32 checksum (one rewritten without it, by h5py say, would let a flipped bit through); "
           "every number finite, omega and dt positive; each frequency's time base the one its omega gives (dt x "
           "steps_per_sample x samples_per_cycle = 2 pi / omega, and the samples at the middles of equal "
           "intervals from start_time: a time base constant, reversed or of another omega is refused); contact "
           "numbers and displacements not negative; no frequency twice in one record; and, for a checkpoint read "
           "with --allow-incomplete, a content that still gives its content_digest. The state it holds is checked "
           "as gr-state(5) says."}};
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
