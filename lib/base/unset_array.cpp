#include "base/unset_array.hpp"

#include <cstdlib>
#include <new>

#include <sys/mman.h>

namespace gr {

void FreeArray::operator()(void* p) const { std::free(p); }

void* unset_bytes(std::size_t count, std::size_t size) {
  constexpr std::size_t huge = std::size_t{2} << 20;
  if (size != 0 && count > static_cast<std::size_t>(-1) / size - huge) throw std::bad_alloc();
  const std::size_t bytes = count * size;
  // Below half a huge page the rounding would waste more than it saves.
  if (bytes < huge / 2) {
    void* p = std::malloc(bytes ? bytes : 1);
    if (!p) throw std::bad_alloc();
    return p;
  }
  const std::size_t rounded = (bytes + huge - 1) / huge * huge;
  void* p = std::aligned_alloc(huge, rounded);
  if (!p) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(p, rounded, MADV_HUGEPAGE);  // advice: where refused, ordinary pages
#endif
  return p;
}

}  // namespace gr
