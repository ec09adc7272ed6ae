// gr-spectrum's table of drive records: the transmission at each
// frequency's drive line or the whole spectra, the harmonics beside, the
// branches apart, so that a test can make the table the tool makes.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "analysis/spectrum.hpp"
#include "model/drive_record.hpp"
#include "table/tsv.hpp"

namespace gr {

struct SpectrumSettings {
  int component = -1;             // 0 x, 1 y; -1 the record's: x shearing, y compressing
  long blocks = default_blocks;   // of cycles, for eta_sem
  bool harmonics = false;         // the harmonics' columns beside the drive line's
  bool full = false;              // the whole spectra instead
  std::vector<std::string> inputs = {"-"};  // the records, "-" standard input
  std::string output = "-";
  bool quiet = false;
};

struct SpectrumTable {
  Table table;                        // sorted by branch, with the records' history
  std::vector<std::string> warnings;  // a record too short for eta_sem, one each
};

// The table of the records s.inputs, each read by read in turn (so that a
// record that is refused stops the reading there: a frequency measured
// twice refused naming both).
SpectrumTable spectrum_table(const SpectrumSettings& s, const std::function<DriveRecord(const std::string& path)>& read);

}  // namespace gr
