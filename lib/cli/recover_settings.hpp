// gr-recover's options read into its settings in two steps: those of the
// protocol at once (the usage errors of --wait and --condition-omega
// among them), the probes' tracking once the state is read (--omega auto
// and --phase auto are the state's, cli/track_options.hpp), so that the
// tool's main only reads the state, calls recovery_table and writes.
#pragma once
#include <string>

#include "base/progress.hpp"
#include "cli/options.hpp"
#include "model/state.hpp"
#include "protocol/recovery.hpp"

namespace gr {

struct RecoverToolSettings {
  RecoverySettings recovery;  // its waits and condition_omega; the drives by recovery_for
  double amplitude = 0;       // the probes'
  double condition_amplitude = 0;
  long condition_cycles = 0;
  std::string input = "-";
  std::string output = "-";
  ProgressMode progress = ProgressMode::off;
  bool quiet = false;
};

// The settings of gr-recover's option table (tools/gr-recover.cpp) that do
// not need the state; usage_error for waits that do not parse or rise, and
// a conditioning frequency neither positive nor auto.
RecoverToolSettings recover_settings(const Args& args);

// s.recovery with the probes' tracking for loaded (tracking_from, which
// appends tool's history line to loaded's history) at s.amplitude, and the
// conditioning drive, the probes' drive at s's conditioning amplitude and
// cycles without transient; usage_error as tracking_from and check_settings.
RecoverySettings recovery_for(const RecoverToolSettings& s, const ToolSpec& tool, const Args& args, State& loaded);

}  // namespace gr
