// gr-nrus' options read into its settings, in one place (the check that no
// output overwrites the reference among them), so that the tool's main only
// calls nrus_tables and writes.
#pragma once
#include "analysis/nrus_table.hpp"
#include "cli/options.hpp"

namespace gr {

// The settings of gr-nrus' option table (tools/gr-nrus.cpp); check_outputs'
// errors for an output that is the --reference file.
NrusSettings nrus_settings(const Args& args);

}  // namespace gr
