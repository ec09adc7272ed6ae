// Splitting a loop over OpenMP threads without changing its numbers: each
// thread takes one contiguous block, and every element is computed from the
// inputs alone, so the results are the same for any thread count.
#pragma once
#include <cstddef>
#include <utility>

#include <omp.h>

namespace gr {

// This thread's block of [0, total): {first, count}. Static and contiguous:
// each thread keeps the same grains and pairs, hot in its own cache, from loop
// to loop (blocks handed out as threads came free ran 2.6x slower at 10^4).
inline std::pair<size_t, size_t> thread_block(size_t total) {
  const size_t threads = static_cast<size_t>(omp_get_num_threads());
  const size_t t = static_cast<size_t>(omp_get_thread_num());
  const size_t lo = total * t / threads, hi = total * (t + 1) / threads;
  return {lo, hi - lo};
}

}  // namespace gr
