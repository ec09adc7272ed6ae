// Progress on standard error, only when it is a terminal and not --quiet.
#pragma once
#include <chrono>
#include <string>

namespace gr {

class Progress {
 public:
  Progress(std::string tool, bool enabled);
  // fraction in [0, 1] of the whole run; what names the current stage.
  void update(double fraction, const std::string& what);
  void finish();

 private:
  std::string tool_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace gr
