// gr-export's options read into its settings, in one place (the usage
// error among them), so that the tool's main only reads, calls
// export_files and writes.
#pragma once
#include "cli/options.hpp"
#include "io/export_run.hpp"

namespace gr {

// The settings of gr-export's option table (tools/gr-export.cpp);
// usage_error for --lammps-input with the data file on standard output.
ExportSettings export_settings(const Args& args);

}  // namespace gr
