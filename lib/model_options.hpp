// The options that set the contact model (DESIGN.md 1), shared by the tools
// that create a state, and the options of the summary report.
#pragma once
#include <vector>

#include "diagnostics.hpp"
#include "options.hpp"
#include "state.hpp"
#include "tool.hpp"

namespace gr {

std::vector<OptionSpec> model_options();
Model model_from(const Args& args);

OptionSpec report_option();
// Prints the summary on stderr unless --quiet, and writes --report if given.
void report_summary(const ToolSpec& tool, const Args& args, const State& s);

}  // namespace gr

namespace gr {
// The man page section that names the summary's columns.
ManSection summary_section();
}  // namespace gr
