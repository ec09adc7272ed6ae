// gr-softspots' options read into its settings, in one place, so that the
// tool's main only reads, calls select_soft_spots and writes.
#pragma once
#include "analysis/softspot_selection.hpp"
#include "cli/options.hpp"

namespace gr {

// The settings of gr-softspots' option table (tools/gr-softspots.cpp); the
// table's groups have already kept the choices of frequency and criterion
// to one each.
SoftSpotSettings softspot_settings(const Args& args);

}  // namespace gr
