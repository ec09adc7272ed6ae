// Whole-file reads and atomic writes, with "-" for the standard streams, so
// that every tool works in a pipe and never leaves a partial output.
#pragma once
#include <string>
#include <vector>

namespace gr {

// Reads all of path ("-": standard input). Refuses an interactive terminal.
std::string read_all(const std::string& path);

struct OutputFile {
  std::string path;  // "-": standard output
  std::string bytes;
  bool binary;       // refused on a terminal
};

// Writes every file under a temporary name in its directory, then renames
// them all: on failure none is left, partial or whole.
void write_outputs(const std::vector<OutputFile>& files);
inline void write_atomic(const std::string& path, const std::string& bytes, bool binary) {
  write_outputs({{path, bytes, binary}});
}

// Whether stderr is a terminal (progress is shown only there).
bool stderr_is_terminal();

}  // namespace gr
