#include "base/interrupt.hpp"

#include <signal.h>

#include <cstring>

namespace gr {

namespace {
// The one place a signal handler can leave word: a process-wide flag.
volatile sig_atomic_t caught = 0;
extern "C" void on_signal(int sig) { caught = sig; }
}  // namespace

void catch_interrupts() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void release_interrupts() {
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
}

int interrupt_signal() { return caught; }

Error interrupted_error(const std::string& message) {
  const int sig = caught ? caught : SIGINT;
  return Error(static_cast<ExitCode>(128 + sig), "", std::string("interrupted by ") +
                                                        (sig == SIGTERM ? "SIGTERM" : "SIGINT") + ": " + message);
}

}  // namespace gr
