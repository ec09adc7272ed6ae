// Whole-file reads and all-or-nothing writes, with "-" for the standard
// streams, so that every tool works in a pipe and never leaves a partial
// output (gr-tools(7), FILES).
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace gr {

// Reads all of path ("-": standard input). Refuses an interactive terminal
// and anything that is not a file, a pipe or a device to read from. check,
// when given, sees the bytes after each block read, with the offset where
// the new ones begin, and throws to stop: so that an input that is plainly
// not what the reader wants (the NUL bytes of /dev/zero where a table is
// expected) is refused at its first block, not once it has filled memory.
using ReadCheck = std::function<void(const std::string& bytes, size_t new_from)>;
std::string read_all(const std::string& path, const ReadCheck& check = {});
// A check for text: data_error naming source at the first NUL byte, which
// no text file holds.
ReadCheck text_check(const std::string& source);

struct OutputFile {
  std::string path;  // "-": standard output
  std::string bytes;
  bool binary;       // refused on a terminal
};

// Checks, before a run, that its outputs can go where they are meant to:
// each is "-", a new file, an existing regular file (a symlink is written
// through to its target), or the null device; no two name the same file,
// standard output included, and none names an input (the null device
// excepted: it holds nothing to clash). Removes the temporaries that killed
// runs of the same targets left behind. Throws usage_error naming the path.
void check_outputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

// Whether path names the null device (/dev/null, or a link or another node
// of the same device): an output there is discarded, not written, and
// replaces nothing (doc/design.md, section 3, says why it alone of the
// devices is taken). Outputs derived from it (a checkpoint, a sidecar) go
// there too.
bool is_null_device(const std::string& path);

// Writes every file under a temporary name in its target's directory
// (synced to disk), then standard output, then renames the temporaries into
// place: when anything fails before the renames, no output appears (one to
// the null device is dropped: what it asks for). Then
// removes the files of then_remove (a checkpoint the outputs replace), at
// once, before the directories are synced: a kill between the two leaves
// both only for that instant.
void write_outputs(const std::vector<OutputFile>& files, const std::vector<std::string>& then_remove = {});
inline void write_atomic(const std::string& path, const std::string& bytes, bool binary) {
  write_outputs({{path, bytes, binary}});
}

// Removes a file if it is there (a checkpoint once the run is complete).
void remove_file(const std::string& path);
bool file_exists(const std::string& path);
// Whether two paths name one existing file (through links, ./, ..).
bool same_file(const std::string& a, const std::string& b);

// Whether stderr is a terminal (progress is shown only there).
bool stderr_is_terminal();

}  // namespace gr
