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

void write_atomic(const std::string& path, const std::string& bytes, bool binary) {
  if (path == "-") {
    if (binary && isatty(STDOUT_FILENO))
      throw usage_error("", "refusing to write HDF5 to a terminal: give -o FILE or a pipe");
    std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::cout.flush();
    if (!std::cout) throw data_error("standard output", "write failed");
    return;
  }
  std::string tmp = path + ".tmp.XXXXXX";
  int fd = mkstemp(tmp.data());
  if (fd < 0) throw data_error(path, std::string("cannot create: ") + std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      throw data_error(path, std::string("write failed: ") + std::strerror(err));
    }
    done += static_cast<size_t>(n);
  }
  // mkstemp makes the file 0600; give it the usual mode.
  fchmod(fd, 0644);
  if (::close(fd) != 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    throw data_error(path, std::string("cannot write: ") + std::strerror(err));
  }
}

bool stderr_is_terminal() { return isatty(STDERR_FILENO); }

}  // namespace gr
