// What the tools that read drive records share: the options that let them
// read a checkpoint (--allow-incomplete) or records of different sweeps as
// one (--mix), and reading records under those rules.
#pragma once
#include <string>
#include <vector>

#include "io/h5file.hpp"
#include "cli/options.hpp"
#include "io/record.hpp"

namespace gr {

OptionSpec allow_incomplete_option();
OptionSpec mix_option();
// The man page section of the checks every record passes as it is read
// (io/record.cpp), for the tools that read records.
ManSection record_checks_section();

// The records of one sweep, read one file after another: each under the
// rules of --allow-incomplete (the checkpoint of an interrupted sweep, when
// allowed, reported on stderr unless --quiet), and each after the first
// refused (data_error) when it belongs to another sweep, unless --mix.
class SweepRecords {
 public:
  SweepRecords(const Args& args, std::string tool) : args_(args), tool_(std::move(tool)) {}
  DriveRecord read(const H5File& file);

 private:
  const Args& args_;
  std::string tool_;
  bool have_first_ = false;
  DriveRecord first_;  // its settings and state, without its frequencies
};

}  // namespace gr
