// The single exit path of every tool: parse, run the body, map errors to one
// line on stderr and an exit code (error.hpp).
#pragma once
#include <functional>

#include "io/h5file.hpp"
#include "cli/options.hpp"
#include "base/progress.hpp"

namespace gr {

int run_tool(const ToolSpec& tool, int argc, char** argv, const std::function<void(const Args&)>& body);

// The progress of --progress and --quiet (their values and rules checked by parse_args).
ProgressMode progress_mode(const Args& args);

// How to store the datasets of an HDF5 output: --compress.
h5::Compression compression_of(const Args& args);

// "tool version (commit; libraries): command line [effective: ...]", one line
// of a file's history.
std::string history_line(const ToolSpec& tool, const Args& args);

}  // namespace gr
