// Errors carry the exit code a tool ends with; the tool wrapper prints them as
// one line "tool: subject: message" (doc/design.md 3).
#pragma once
#include <cstdarg>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gr {

enum ExitCode : int {
  exit_ok = 0,
  exit_data = 1,        // unreadable or invalid input, unwritable output
  exit_usage = 2,       // bad command line
  exit_simulation = 3,  // the run itself failed: no convergence, instability
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, std::string subject, const std::string& message)
      : std::runtime_error(message), code_(code), subject_(std::move(subject)) {}
  ExitCode code() const { return code_; }
  // The file or option the message is about; empty when there is none.
  const std::string& subject() const { return subject_; }

 private:
  ExitCode code_;
  std::string subject_;
};

inline Error usage_error(const std::string& subject, const std::string& message) {
  return Error(exit_usage, subject, message);
}
inline Error data_error(const std::string& subject, const std::string& message) {
  return Error(exit_data, subject, message);
}
inline Error simulation_error(const std::string& message) {
  return Error(exit_simulation, "", message);
}

// Throws data_error(subject, message) unless ok: a check of input data.
inline void require(bool ok, const std::string& subject, const std::string& message) {
  if (!ok) throw data_error(subject, message);
}

// A number as messages print it: six significant digits.
inline std::string message_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// printf into a string: the lines a library function hands its tool to
// print, in the tool's formats.
__attribute__((format(printf, 1, 2))) inline std::string printed(const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  std::string out(static_cast<size_t>(std::vsnprintf(nullptr, 0, format, args)), '\0');
  va_end(args);
  std::vsnprintf(out.data(), out.size() + 1, format, again);
  va_end(again);
  return out;
}

}  // namespace gr
