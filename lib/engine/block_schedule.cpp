#include "engine/block_schedule.hpp"

#include <algorithm>
#include <exception>

#include "engine/parallel.hpp"

namespace gr {

struct BlockSchedule::Totals {
  double max2 = 0.0;  // largest squared displacement since the last rebuild
  long contacts = 0;
  std::exception_ptr failure;
};

// Advances the grains lo .. lo + count - 1 by one step. Called by the calling
// thread alone for all grains (barrier, single and master then bind to no
// team and cost nothing), or by every thread of a team for its block, with a
// barrier only where a stage reads what other threads wrote: the drifted
// positions and surface speeds, then the pair forces. The rare rebuild runs
// on one thread; an exception is kept in totals, not thrown out of a team.
void BlockSchedule::advance_block(size_t lo, size_t count, const Neighbours& nl, StepStages& stages, Totals& totals,
                                  double* busy) {
  // The time this thread works, waits left out, when a team balances its
  // blocks (busy non-null).
  double mark = busy ? omp_get_wtime() : 0.0, worked = 0.0;
  auto work_done = [&] {
    if (busy) worked += omp_get_wtime() - mark;
  };
  auto work_starts = [&] {
    if (busy) mark = omp_get_wtime();
  };
  const double m = stages.drift(lo, count);
#pragma omp critical
  totals.max2 = std::max(totals.max2, m);
#pragma omp master
  stages.drift_piston();
  work_done();
#pragma omp barrier
  work_starts();
  // Every thread takes the same decision, and all have taken it (the
  // barrier) before the rebuild changes what it reads.
  if (stages.stale(totals.max2)) {
#pragma omp barrier
#pragma omp single
    try {
      stages.rebuild();
    } catch (...) {
      totals.failure = std::current_exception();
    }
  }
  if (totals.failure) return;
  // The pairs whose first grain is in this block: their forces are summed
  // mostly by this thread, from its own cache.
  const size_t first_pair = nl.first_pair[lo], pairs = nl.first_pair[lo + count] - first_pair;
  const long touching = stages.pair_forces(first_pair, pairs);
#pragma omp atomic
  totals.contacts += touching;
  work_done();
#pragma omp barrier
  work_starts();
  stages.kick(lo, count);
  work_done();
  if (busy) *busy += worked;  // once: the threads' entries share a cache line
}

long BlockSchedule::step(size_t n, const Neighbours& nl, StepStages& stages) {
  Totals totals;
  // One team for the whole step from parallel_min grains: forking per loop
  // cost more than the loops at 10^4. Else, and with one thread, no OpenMP
  // region at all (even a team of one costs ~2 us to fork here, a fifth of a
  // step at N = 700).
  const size_t threads = static_cast<size_t>(omp_get_max_threads());
  if (n >= settings_.parallel_min && threads > 1 && serial_steps_ == 0) {
    if (block_start_.size() != threads + 1) {
      block_start_.resize(threads + 1);
      for (size_t t = 0; t <= threads; ++t) block_start_[t] = n * t / threads;
      block_busy_.assign(threads, 0.0);
      balance_countdown_ = balance_interval;
    }
    if (balance_countdown_ == balance_interval) interval_start_ = omp_get_wtime();
#pragma omp parallel num_threads(threads)
    {
      const size_t t = static_cast<size_t>(omp_get_thread_num());
      if (static_cast<size_t>(omp_get_num_threads()) == threads) {
        advance_block(block_start_[t], block_start_[t + 1] - block_start_[t], nl, stages, totals, &block_busy_[t]);
      } else {  // a smaller team than asked for: equal blocks, this step
        const auto [lo, count] = thread_block(n);
        advance_block(lo, count, nl, stages, totals, nullptr);
      }
    }
    if (--balance_countdown_ == 0) balance_blocks(n);
  } else {
    if (serial_steps_ > 0) --serial_steps_;
    advance_block(0, n, nl, stages, totals, nullptr);
  }
  if (totals.failure) std::rethrow_exception(totals.failure);
  return totals.contacts;
}

void BlockSchedule::balance_blocks(size_t n) {
  balance_countdown_ = balance_interval;
  const size_t threads = block_busy_.size();
  // A team that took twice as long as its threads worked in all was beaten
  // by one thread, by far: the cores are taken by others (two sweeps side by
  // side, each with a thread per core, ran 30x slower than serial here, the
  // threads waiting at barriers for ones the system had put aside). Then go
  // on alone for a while, twice as long at each failed try. (Twice: a
  // thread held up for a few ms made one interval in six 1.5x slower.)
  double worked = 0.0;
  for (double b : block_busy_) worked += b;
  if (settings_.serial_fallback && omp_get_wtime() - interval_start_ > 2.0 * worked) {
    serial_steps_ = serial_backoff_;
    serial_backoff_ = std::min(2 * serial_backoff_, max_serial_backoff);
    return block_busy_.assign(threads, 0.0);
  }
  serial_backoff_ = min_serial_backoff;
  // Each thread's share of the grains in proportion to its speed (grains per
  // second of work), none below a quarter of an equal share, so that a thread
  // held up for a while does not lose its block for good.
  std::vector<double> share(threads);
  double total = 0.0;
  for (size_t t = 0; t < threads; ++t) {
    if (block_busy_[t] <= 0.0) return block_busy_.assign(threads, 0.0);
    share[t] = static_cast<double>(block_start_[t + 1] - block_start_[t]) / block_busy_[t];
    total += share[t];
  }
  double sum = 0.0;
  for (double& v : share) sum += v = std::max(v / total, 0.25 / static_cast<double>(threads));
  // Blocks halfway from the present ones to those shares: the speeds are noisy.
  double target = 0.0;
  for (size_t t = 1; t < threads; ++t) {
    target += static_cast<double>(n) * share[t - 1] / sum;
    const double start = 0.5 * (static_cast<double>(block_start_[t]) + target);
    block_start_[t] = std::clamp(static_cast<size_t>(start), block_start_[t - 1], n);
  }
  block_busy_.assign(threads, 0.0);
}

}  // namespace gr
