// gr-export's run: a state or trajectory turned into the files of another
// program, extended XYZ or LAMMPS' data file and input, so that the tool's
// main only reads, calls export_files and writes.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "base/byte_stream.hpp"
#include "io/h5file.hpp"

namespace gr {

enum class ExportFormat { xyz, lammps };

struct ExportSettings {
  ExportFormat format = ExportFormat::xyz;
  std::optional<long> frame;  // the one frame to write; none: all for xyz, the last for lammps
  std::string input = "-";
  std::string output = "-";                 // the export; a file's name with lammps_input, which reads it
  std::optional<std::string> lammps_input;  // the LAMMPS input's file
  bool quiet = false;
};

struct Export {
  std::vector<OutputFile> files;  // the export first, then the LAMMPS input
  std::string summary;            // e.g. "3 frames of 60 grains as extended XYZ"
};

// The files of file (a state, a record or a trajectory) as s says; history
// is the line the LAMMPS input ends its history with. data_error for a
// trajectory without frames, usage_error for an s.frame past its last.
Export export_files(const ExportSettings& s, const H5File& file, const std::string& history);

}  // namespace gr
