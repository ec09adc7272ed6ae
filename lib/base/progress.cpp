#include "base/progress.hpp"

#include <cstdio>

namespace gr {

Progress::Progress(std::string tool, ProgressMode mode)
    : tool_(std::move(tool)), mode_(mode), start_(std::chrono::steady_clock::now()), last_(start_) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(double fraction, const std::string& what) {
  if (mode_ == ProgressMode::off) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double left = fraction > 1e-3 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  if (mode_ == ProgressMode::lines) {
    if (what == stage_) return;
    stage_ = what;
    if (fraction > 1e-3)
      std::fprintf(stderr, "%s: %s: %.1f%% done, elapsed %.0f s, left ~%.0f s\n", tool_.c_str(), what.c_str(),
                   100.0 * fraction, elapsed, left);
    else
      std::fprintf(stderr, "%s: %s: %.1f%% done, elapsed %.0f s\n", tool_.c_str(), what.c_str(), 100.0 * fraction,
                   elapsed);
    std::fflush(stderr);
    return;
  }
  if (now - last_ < std::chrono::milliseconds(200) && fraction < 1.0) return;
  last_ = now;
  shown_ = true;
  std::fprintf(stderr, "\r%s: %-28s %5.1f%%  elapsed %6.0fs  left ~%6.0fs ", tool_.c_str(), what.c_str(),
               100.0 * fraction, elapsed, left);
  std::fflush(stderr);
}

void Progress::finish() {
  abandon();
  if (mode_ == ProgressMode::lines) std::fprintf(stderr, "%s: done in %.0f s\n", tool_.c_str(), elapsed());
}

void Progress::abandon() {
  if (shown_) std::fprintf(stderr, "\r\033[K");
  shown_ = false;
}

}  // namespace gr
