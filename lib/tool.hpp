// The single exit path of every tool: parse, run the body, map errors to one
// line on stderr and an exit code (error.hpp).
#pragma once
#include <functional>

#include "options.hpp"

namespace gr {

int run_tool(const ToolSpec& tool, int argc, char** argv, const std::function<void(const Args&)>& body);

// "tool version (commit; libraries): command line [effective: ...]", one line
// of a file's history.
std::string history_line(const ToolSpec& tool, const Args& args);

}  // namespace gr
