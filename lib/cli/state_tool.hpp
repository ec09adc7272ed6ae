// What the tools that write a state share: the options of the contact model
// (doc/design.md 1), the summary report, and writing state and report together.
#pragma once
#include <vector>

#include "base/error.hpp"
#include "engine/diagnostics.hpp"
#include "cli/options.hpp"
#include "model/state.hpp"
#include "cli/tool.hpp"

namespace gr {

std::vector<OptionSpec> model_options();
Model model_from(const Args& args);
// --friction and --stiffness-ratio (gr-pack, gr-load), and the choice of
// law they make (model/contact_law.hpp chosen_law applies it).
std::vector<OptionSpec> friction_options();
FrictionChoice friction_choice(const Args& args);
// chosen_law's refusal as the usage error of the option that made it
// (exit 2): gr-pack's as it reads its options, gr-load's once it has read the state.
Error law_choice_usage(const LawChoiceError& e);

OptionSpec report_option();
// Appends this invocation to the history, writes the state to --output and
// the summary to --report (both or neither), and prints the summary on
// stderr unless --quiet.
void write_state_outputs(const ToolSpec& tool, const Args& args, State& s);

// The man page section that names the summary's columns.
ManSection summary_section();
// The man page section on the threads of a preparation (gr-pack, gr-load).
ManSection preparation_threads_section();

}  // namespace gr
