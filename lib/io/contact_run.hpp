// gr-contacts' table of its inputs, told apart by their format: drive
// records, one row per frequency, or one state, one row per grain.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "io/h5file.hpp"
#include "model/drive_record.hpp"
#include "table/tsv.hpp"

namespace gr {

struct ContactSettings {
  std::vector<std::string> inputs = {"-"};  // records, or one state; "-" standard input
  std::string output = "-";
  bool quiet = false;
};

struct ContactTable {
  Table table;          // with the inputs' history; a record's rows sorted by branch
  std::string summary;  // of a state, its grains, <Z_c> and rattlers; "" for records
};

// The table of s.inputs, read one after another, a record by read_record
// (the tool's rules for checkpoints and mixed sweeps); usage_error for a
// state given with other inputs.
ContactTable contact_table(const ContactSettings& s, const std::function<DriveRecord(const H5File&)>& read_record);

}  // namespace gr
