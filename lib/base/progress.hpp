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
  // A run that ends by an exception clears its line before the error is printed.
  ~Progress() { abandon(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  // fraction in [0, 1] of the whole run; what names the current stage.
  void update(double fraction, const std::string& what);
  // The run is complete: clears the terminal's line, or says "done in N s" to a log.
  void finish();
  // The run stops short (an interrupt, an error): clears the terminal's line,
  // and says nothing more; the message of why follows.
  void abandon();
  double elapsed() const;  // seconds since the start

 private:
  std::string tool_;
  ProgressMode mode_;
  std::chrono::steady_clock::time_point start_, last_;
  std::string stage_;  // the stage of the last line (lines mode)
  bool shown_ = false; // a terminal line is showing
};

}  // namespace gr
