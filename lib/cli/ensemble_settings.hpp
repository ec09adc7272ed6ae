// gr-ensemble's options read into its settings, in one place, so that the
// tool's main only reads the tables, calls ensemble_of and writes.
#pragma once
#include "analysis/ensemble.hpp"
#include "cli/options.hpp"

namespace gr {

// The settings of gr-ensemble's option table (tools/gr-ensemble.cpp), the
// labels one per table (1, 2, ..., K unless --labels); usage_error for no
// table, or for --labels that do not give one label per table.
EnsembleSettings ensemble_settings(const Args& args);

}  // namespace gr
