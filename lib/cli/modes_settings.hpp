// gr-modes' options read into its settings, in one place (the usage errors
// of --omega and --near among them), so that the tool's main only reads the
// state, calls modes_files and writes.
#pragma once
#include "cli/options.hpp"
#include "io/modes_run.hpp"

namespace gr {

// The settings of gr-modes' option table (tools/gr-modes.cpp); usage_error
// for an --omega that does not parse and --near with all modes.
ModesRunSettings modes_settings(const Args& args);

}  // namespace gr
