#include "byte_stream.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

#include "error.hpp"

namespace gr {

std::string read_all(const std::string& path) {
  if (path == "-") {
    if (isatty(STDIN_FILENO))
      throw usage_error("", "no input file given and standard input is a terminal");
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw data_error(path, std::strerror(errno));
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

namespace {

void write_stdout(const OutputFile& f) {
  std::cout.write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
  std::cout.flush();
  if (!std::cout) throw data_error("standard output", "write failed");
}

// Writes a temporary file beside path and returns its name.
std::string write_temporary(const OutputFile& f) {
  std::string tmp = f.path + ".tmp.XXXXXX";
  int fd = mkstemp(tmp.data());
  if (fd < 0) throw data_error(f.path, std::string("cannot create: ") + std::strerror(errno));
  size_t done = 0;
  while (done < f.bytes.size()) {
    ssize_t n = ::write(fd, f.bytes.data() + done, f.bytes.size() - done);
    if (n < 0) {
      int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw data_error(f.path, std::string("write failed: ") + std::strerror(err));
    }
    done += static_cast<size_t>(n);
  }
  // mkstemp makes the file 0600; give it the usual mode.
  fchmod(fd, 0644);
  if (::close(fd) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    throw data_error(f.path, std::string("write failed: ") + std::strerror(err));
  }
  return tmp;
}

}  // namespace

void write_outputs(const std::vector<OutputFile>& files) {
  for (const auto& f : files)
    if (f.path == "-" && f.binary && isatty(STDOUT_FILENO))
      throw usage_error("", "refusing to write HDF5 to a terminal: give -o FILE or a pipe");
  std::vector<std::string> temporaries;
  try {
    for (const auto& f : files)
      if (f.path != "-") temporaries.push_back(write_temporary(f));
  } catch (...) {
    for (const auto& t : temporaries) ::unlink(t.c_str());
    throw;
  }
  size_t k = 0;
  for (const auto& f : files) {
    if (f.path == "-") continue;
    if (std::rename(temporaries[k].c_str(), f.path.c_str()) != 0) {
      int err = errno;
      for (size_t j = k; j < temporaries.size(); ++j) ::unlink(temporaries[j].c_str());
      throw data_error(f.path, std::string("cannot write: ") + std::strerror(err));
    }
    ++k;
  }
  for (const auto& f : files)
    if (f.path == "-") write_stdout(f);
}

bool stderr_is_terminal() { return isatty(STDERR_FILENO); }

}  // namespace gr
