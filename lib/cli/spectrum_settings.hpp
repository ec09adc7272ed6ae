// gr-spectrum's options read into its settings, in one place, so that the
// tool's main only reads the records through spectrum_table and writes.
#pragma once
#include "analysis/spectrum_table.hpp"
#include "cli/options.hpp"

namespace gr {

// The settings of gr-spectrum's option table (tools/gr-spectrum.cpp);
// usage_error for fewer than 2 blocks.
SpectrumSettings spectrum_settings(const Args& args);

}  // namespace gr
