// gr-load's options read into its settings, in one place (the usage error
// of a load that holds nothing together among them), so that the tool's
// main only reads the state, calls load and writes it.
#pragma once
#include <string>

#include "base/progress.hpp"
#include "cli/options.hpp"
#include "protocol/loading.hpp"

namespace gr {

struct LoadToolSettings {
  LoadSettings load;  // its law chosen by --friction and --stiffness-ratio
  std::string input = "-";
  ProgressMode progress = ProgressMode::off;
};

// The settings of gr-load's option table (tools/gr-load.cpp); usage_error
// for p = 0 with gravity off.
LoadToolSettings load_settings(const Args& args);

}  // namespace gr
