// Whole-file reads and atomic writes, with "-" for the standard streams, so
// that every tool works in a pipe and never leaves a partial output.
#pragma once
#include <string>

namespace gr {

// Reads all of path ("-": standard input). Refuses an interactive terminal.
std::string read_all(const std::string& path);

// Writes bytes to path ("-": standard output) under a temporary name in the
// same directory, then renames it; on failure nothing is left. A binary
// stream is refused on a terminal.
void write_atomic(const std::string& path, const std::string& bytes, bool binary);

// Whether stderr is a terminal (progress is shown only there).
bool stderr_is_terminal();

}  // namespace gr
