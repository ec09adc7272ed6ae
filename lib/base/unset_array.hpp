// Large arrays left unset, for scratch that is written before it is read
// (gr-drive's measured window of positions), on huge pages where the kernel
// gives them on request (Linux's transparent huge pages, madvise mode): their
// first touch then takes a page fault per 2 MB instead of one per 4 kB, which
// in a virtual machine can cost more than the writes themselves.
#pragma once
#include <cstddef>
#include <memory>

namespace gr {

struct FreeArray {
  void operator()(void* p) const;
};
template <class T>
using UnsetArray = std::unique_ptr<T[], FreeArray>;

// count elements of size bytes each; from 1 MB up, rounded up to and aligned
// on 2 MB.
void* unset_bytes(std::size_t count, std::size_t size);

template <class T>
UnsetArray<T> unset_array(std::size_t count) {
  return UnsetArray<T>(static_cast<T*>(unset_bytes(count, sizeof(T))));
}

}  // namespace gr
