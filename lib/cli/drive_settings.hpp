// gr-drive's options read into its settings, in one place (the default
// checkpoint, the rules for the null device and the usage errors among
// them), so that the tool's main only reads the state, calls run_drive and
// leaves the writing to it.
#pragma once
#include "cli/options.hpp"
#include "io/drive_run.hpp"

namespace gr {

// The settings of gr-drive's option table (tools/gr-drive.cpp); usage_error
// for an --omega that does not parse, --resume without a checkpoint, and a
// trajectory to standard output.
DriveRunSettings drive_settings(const Args& args);

}  // namespace gr
