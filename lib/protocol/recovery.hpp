// Conditioning and recovery (gr-recover(1)): the packing is driven hard at
// one frequency for a number of cycles, the drive is removed, and the
// resonance is probed at log-spaced waiting times while the packing rests
// under the static load alone. Each probe is a resonance tracking at small
// amplitude (protocol/tracking.hpp) of a copy of the state at that waiting
// time, so that the probes do not touch the packing whose recovery they
// follow: the rest goes on from the state the previous wait left.
#pragma once
#include <string>
#include <vector>

#include "base/progress.hpp"
#include "model/state.hpp"
#include "protocol/tracking.hpp"
#include "table/tsv.hpp"

namespace gr {

struct RecoverySettings {
  TrackSettings probe;       // the probes' tracking, amplitude included
  DriveSettings condition;   // the conditioning drive: mode, amplitude, cycles (all measured), samples, dt
  double condition_omega = 0;  // 0: the frequency the probe before conditioning found
  std::vector<double> waits;   // times after the drive is removed, rising, > 0 [t0]
};

struct RecoveryProbe {
  double wait = 0;  // [t0]
  Tracked tracked;
};

struct Recovery {
  Tracked before;           // the probe of the input state
  double condition_omega = 0;
  double condition_eta = 0, condition_epsilon = 0;  // over the conditioning cycles
  std::vector<RecoveryProbe> after;
};

// The whole protocol on a copy of the loaded state. Throws as a sweep does
// (interrupted_error, simulation_error), and simulation_error naming the
// probe when the probe of the input state does not converge.
Recovery recover(const State& loaded, const RecoverySettings& settings, Progress& progress);

// gr-recover's table: one row per waiting time.
const Columns& recovery_columns();
void add_recovery_rows(Table& t, const Recovery& r, const RecoverySettings& settings, double static_load);

struct RecoveryTable {
  Table table;                       // one row per waiting time, with loaded's history
  std::vector<std::string> summary;  // lines for standard error: the probe before and the conditioning, each wait
};

// gr-recover's run: recover, SIGINT and SIGTERM caught first (they end it
// at once, interrupted_error), and its table and summary.
RecoveryTable recovery_table(const State& loaded, const RecoverySettings& settings, Progress& progress);

}  // namespace gr
