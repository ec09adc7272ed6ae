// gr-fit's options read into its settings, in one place, so that the tool's
// main only reads, calls fit_table and writes.
#pragma once
#include "analysis/fit_modes.hpp"
#include "cli/options.hpp"

namespace gr {

// The settings of gr-fit's option table (tools/gr-fit.cpp); the table's
// rules have already kept the modes to exactly one, and each option with
// what it needs.
FitSettings fit_settings(const Args& args);

}  // namespace gr
