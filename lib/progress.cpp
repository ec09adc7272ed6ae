#include "progress.hpp"

#include <cstdio>

namespace gr {

Progress::Progress(std::string tool, bool enabled)
    : tool_(std::move(tool)), enabled_(enabled), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(double fraction, const std::string& what) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200) && fraction < 1.0) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = fraction > 1e-3 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r%s: %-28s %5.1f%%  elapsed %6.0fs  left ~%6.0fs ", tool_.c_str(), what.c_str(),
               100.0 * fraction, elapsed, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_) std::fprintf(stderr, "\r\033[K");
}

}  // namespace gr
