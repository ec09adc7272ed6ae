// Where a time step runs: the stages of ForceField's staged evaluation (with
// the integrator's kicks and drift around them) on the calling thread alone,
// or on a team of OpenMP threads, each over its own block of grains, with a
// barrier only where a stage reads what other threads wrote; the blocks moved
// so that the threads finish together, and the team left for a while when it
// ran slower than one thread would. Each element of a stage is computed from
// its inputs alone, in a fixed order, so no result depends on the schedule.
#pragma once
#include <cstddef>
#include <vector>

#include "engine/neighbours.hpp"

namespace gr {

struct ThreadSettings {
  // Grains from which a step runs on OpenMP threads: below it forking and
  // the barriers cost more than they save (2 threads on this 2-core VM: 0.7x
  // at N = 700, 1.0x at 2100, 1.16x at 3500; bench/scaling: 1.5-1.7x at 10^4,
  // 2.0-2.2x at 10^5).
  // Same results either way.
  size_t parallel_min = 10000;
  // Whether a step may leave the threads for a while when they ran slower
  // than one thread would (cores taken by other programs); off to test the
  // threads whatever the machine does.
  bool serial_fallback = true;
};

// One step's work, stage by stage, as a schedule runs it: each block stage
// over a block of grains (or of the pairs whose first grain is in it), the
// others once, on one thread.
class StepStages {
 public:
  // The first half of the step for grains lo .. lo + count - 1 (half kick,
  // drift, predicted velocities, surface speeds); returns their largest
  // squared displacement since the last neighbour rebuild.
  virtual double drift(size_t lo, size_t count) = 0;
  // Once, while the grains drift: the piston's half of the same, the clock.
  virtual void drift_piston() = 0;
  // After all drifted: whether the neighbour lists must be rebuilt, given
  // the largest squared displacement of all grains (the same answer on
  // every thread), and the rebuild, once.
  virtual bool stale(double max2) = 0;
  virtual void rebuild() = 0;
  // After the rebuild: the pairs first .. first + count - 1; returns how many touch.
  virtual long pair_forces(size_t first, size_t count) = 0;
  // After all pairs: the forces on grains lo .. lo + count - 1 and the
  // second half kick.
  virtual void kick(size_t lo, size_t count) = 0;

 protected:
  ~StepStages() = default;
};

class BlockSchedule {
 public:
  explicit BlockSchedule(ThreadSettings settings = {}) : settings_(settings) {}
  // Runs one step of n grains, whose pairs nl lists (read after the
  // rebuild); returns the number of touching pairs. What a stage threw
  // (the rebuild on a team) is thrown here.
  long step(size_t n, const Neighbours& nl, StepStages& stages);
  const ThreadSettings& settings() const { return settings_; }

 private:
  // What the threads of one step combine.
  struct Totals;
  void advance_block(size_t lo, size_t count, const Neighbours& nl, StepStages& stages, Totals& totals,
                     double* busy);
  void balance_blocks(size_t n);
  ThreadSettings settings_;
  // The team's blocks of grains: thread t advances block_start_[t] ..
  // block_start_[t + 1] - 1. Moved every balance_interval steps so that the
  // threads finish together (the cores of a shared machine differ in speed
  // from minute to minute); no result depends on where they lie.
  static constexpr long balance_interval = 20;
  std::vector<size_t> block_start_;
  std::vector<double> block_busy_;  // seconds each thread worked since the last move
  long balance_countdown_ = 0;
  double interval_start_ = 0.0;  // wall clock at the start of the balance interval
  // Steps to run on the calling thread alone, when the team was slower than
  // one thread (see balance_blocks), and how long the next such spell lasts.
  static constexpr long min_serial_backoff = 1000, max_serial_backoff = 64000;
  long serial_steps_ = 0;
  long serial_backoff_ = min_serial_backoff;
};

}  // namespace gr
