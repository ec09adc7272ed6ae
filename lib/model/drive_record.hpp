// The drive record as data (the sweep's result): per frequency the sampled
// wall forces, piston position and contact number, and per grain the mean
// position and largest displacement; the state the sweep ended in. Its file
// format is io/record.hpp (man/gr-record.5).
#pragma once
#include <string>
#include <vector>

#include "model/state.hpp"

namespace gr {

// What a record (and a sweep) may hold: enough for any study, and small
// enough that no product of these overflows.
inline constexpr long max_cycles = 1000000;
inline constexpr long min_samples_per_cycle = 3;
inline constexpr long max_samples_per_cycle = 100000;
inline constexpr long max_samples = 100000000;  // per frequency
inline constexpr long max_frequencies = 100000;
inline constexpr long max_steps_per_sample = 1000000000;

// The branch of a frequency: the direction the sweep went when it measured
// it (gr-drive --direction), which on a resonance that jumps decides which
// of two states the packing is in. Tables write it as a number.
inline constexpr int branch_up = 1, branch_down = -1;

struct FrequencyRecord {
  double omega = 0;
  int branch = branch_up;  // branch_up: reached from below; branch_down: from above
  double dt = 0;
  long steps_per_sample = 0;
  double start_time = 0;  // time at the start of the first measured sample
  // One entry per sample: the mean over the sample's interval for forces and
  // contact numbers, the value at its end for the piston.
  std::vector<double> time;  // middle of each interval
  std::vector<double> top_x, top_y, bottom_x, bottom_y;  // forces of the grains on the walls
  std::vector<double> piston_x, piston_y;
  std::vector<double> contacts;  // mean grain-grain contacts per grain, <Z_c>
  // Per grain, over the measured cycles (doc/design.md 2.6).
  std::vector<double> mean_x, mean_y, max_displacement;
};

struct DriveRecord {
  std::string mode = "compress";  // or "shear"
  double amplitude = 0;           // A, as given
  double drive_force = 0;         // the force amplitude on the piston, A/10
  long transient = 20, cycles = 50, samples_per_cycle = 64;
  bool independent = false;
  bool complete = false;  // false while the sweep runs (or if it was interrupted)
  std::string input_digest;  // state_digest of the state the sweep started from
  std::string settings;      // the sweep's settings as text: a checkpoint resumes only the same
  std::vector<FrequencyRecord> sweep;
  State state;  // where the sweep ended (or the input state, with --independent)
  std::vector<std::string> history;
  // Of a checkpoint as read: the record_digest it was written with ("" if none).
  std::string content_digest;
};

// A digest of everything a record holds but its history: the settings, the
// state and every number of every frequency. A checkpoint carries it, and a
// resume goes on only from one whose content still gives it.
std::string record_digest(const DriveRecord& r);

// Why two records may not be analysed as one sweep (another mode,
// amplitude, load, packing or protocol), or "" when they may.
std::string mismatch(const DriveRecord& a, const DriveRecord& b);

}  // namespace gr
