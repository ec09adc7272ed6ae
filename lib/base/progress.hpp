// Progress of a long run on standard error: a line rewritten in place on a
// terminal, or, for a log file or pipe (--progress always), one line per
// stage or frequency with the elapsed and the estimated remaining time.
#pragma once
#include <chrono>
#include <string>

namespace gr {

enum class ProgressMode { off, terminal, lines };

class Progress {
 public:
  Progress(std::string tool, ProgressMode mode);
  // fraction in [0, 1] of the whole run; what names the current stage.
  void update(double fraction, const std::string& what);
  void finish();
  double elapsed() const;  // seconds since the start

 private:
  std::string tool_;
  ProgressMode mode_;
  std::chrono::steady_clock::time_point start_, last_;
  std::string stage_;  // the stage of the last line (lines mode)
};

}  // namespace gr
