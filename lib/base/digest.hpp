// FNV-1a over bytes: a short digest, fixed, the same on every machine, of
// what a file holds (a state, a checkpoint) or of a name. Not a MAC with a
// secret key: it tells a changed or damaged content, not a forged one.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace gr {

struct Digest {
  uint64_t h = 1469598103934665603ull;
  void add(const void* data, size_t size) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t k = 0; k < size; ++k) h = (h ^ p[k]) * 1099511628211ull;
  }
  void add(double v) { add(&v, sizeof v); }
  void add(const std::vector<double>& v) {
    const uint64_t n = v.size();
    add(&n, sizeof n);
    if (!v.empty()) add(v.data(), v.size() * sizeof(double));
  }
  // With its length, so that two texts in a row are told from their concatenation.
  void add(const std::string& text) {
    const uint64_t n = text.size();
    add(&n, sizeof n);
    add(text.data(), text.size());
  }
  // 16 hex digits.
  std::string hex() const {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
  }
};

}  // namespace gr
