#include "base/byte_stream.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "base/digest.hpp"
#include "base/error.hpp"

namespace gr {

namespace {

std::string errno_text() { return std::strerror(errno); }

std::string directory_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Where a write to path lands: path itself, or the end of its chain of
// symlinks (which need not exist yet).
std::string write_target(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    char buf[PATH_MAX];
    const ssize_t n = readlink(p.c_str(), buf, sizeof buf - 1);
    if (n < 0) return p;
    const std::string link(buf, static_cast<size_t>(n));
    p = link[0] == '/' ? link : directory_of(p) + "/" + link;
  }
  throw usage_error(path, "too many levels of symbolic links");
}

// The temporaries of one target: hidden, named for the target, the host and
// the process, so that a later run can tell those whose writer is gone.
std::string host_name() {
  char buf[256] = "host";
  gethostname(buf, sizeof buf - 1);
  buf[sizeof buf - 1] = '\0';
  return buf;
}
// A name may be as long as the file system allows (NAME_MAX, 255 bytes),
// and the temporary of a long one must still fit: its name is then cut,
// and a digest of the whole name keeps it one target's.
std::string temporary_prefix(const std::string& target) {
  const std::string base = base_of(target), tail = ".gr-tmp-" + host_name() + "-";
  // "." + name + tail + pid (at most 10 digits) + "-XXXXXX"
  const size_t room = NAME_MAX - 1 - tail.size() - 10 - 7;
  if (base.size() <= room) return "." + base + tail;
  Digest digest;
  digest.add(base.data(), base.size());
  return "." + base.substr(0, room - 17) + "~" + digest.hex() + tail;
}

// A writer is gone when no process has its number, or when it has been
// killed and not yet reaped: a zombie still answers kill(pid, 0), and in a
// container whose first process never reaps, it stays one for good.
bool process_gone(long pid) {
  if (kill(static_cast<pid_t>(pid), 0) != 0) return errno == ESRCH;
  std::FILE* f = std::fopen(("/proc/" + std::to_string(pid) + "/stat").c_str(), "r");
  if (!f) return false;
  char buf[512];
  const size_t n = std::fread(buf, 1, sizeof buf - 1, f);
  std::fclose(f);
  buf[n] = '\0';
  const char* paren = std::strrchr(buf, ')');  // the name in parentheses may hold anything
  return paren && paren[1] == ' ' && (paren[2] == 'Z' || paren[2] == 'X');
}

void remove_stale_temporaries(const std::string& target) {
  const std::string dir = directory_of(target), prefix = temporary_prefix(target);
  DIR* d = opendir(dir.c_str());
  if (!d) return;
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid > 0 && process_gone(pid)) unlink((dir + "/" + name).c_str());
  }
  closedir(d);
}

// The identity of the file a path names, or for a path not there yet, of
// its directory and name: two paths of one file compare equal.
struct FileId {
  dev_t dev = 0;
  ino_t ino = 0;
  std::string name;  // only for a file not there yet
  bool operator==(const FileId& o) const { return dev == o.dev && ino == o.ino && name == o.name; }
};

bool identify(const std::string& path, FileId& id) {
  struct stat st;
  if (stat(path.c_str(), &st) == 0) {
    id = {st.st_dev, st.st_ino, ""};
    return true;
  }
  if (stat(directory_of(path).c_str(), &st) == 0) {
    id = {st.st_dev, st.st_ino, base_of(path)};
    return true;
  }
  return false;
}

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// Refuses an existing target that is not a regular file, but the null device.
void check_replaceable(const std::string& path, const std::string& target) {
  struct stat st;
  if (stat(target.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !is_null_device(target))
    throw usage_error(path, std::string("is ") + kind_of(st.st_mode) +
                                ": an output replaces only regular files (- is standard output)");
}

mode_t new_file_mode() {
  const mode_t mask = umask(0);
  umask(mask);
  return 0666 & ~mask;
}

void write_stdout(const OutputFile& f) {
  std::cout.write(f.bytes.data(), static_cast<std::streamsize>(f.bytes.size()));
  std::cout.flush();
  if (!std::cout) throw data_error("standard output", "write failed");
}

// A new temporary beside target, open (its descriptor in fd); data_error
// naming path when it cannot be made.
std::string create_temporary(const std::string& path, const std::string& target, int& fd) {
  std::string tmp = directory_of(target) + "/" + temporary_prefix(target) + std::to_string(getpid()) + "-XXXXXX";
  fd = mkstemp(tmp.data());
  if (fd < 0) throw data_error(path, "cannot create: " + errno_text());
  return tmp;
}

// Before a run: that path's temporary can be made in its directory (there,
// writable, on a file system not read-only), made and removed at once, and
// that its name fits, so that a run learns it cannot write its output
// before it runs, not after.
void probe_directory(const std::string& path, const std::string& target) {
  if (base_of(target).size() > NAME_MAX)
    throw data_error(path, "cannot create: the name is longer than " + std::to_string(NAME_MAX) + " bytes");
  int fd = -1;
  const std::string tmp = create_temporary(path, target, fd);
  ::close(fd);
  ::unlink(tmp.c_str());
}

// Writes a temporary beside target, synced to disk, and returns its name.
std::string write_temporary(const OutputFile& f, const std::string& target) {
  int fd = -1;
  const std::string tmp = create_temporary(f.path, target, fd);
  auto fail = [&](const std::string& what) {
    const std::string why = errno_text();
    ::close(fd);
    ::unlink(tmp.c_str());
    throw data_error(f.path, what + ": " + why);
  };
  size_t done = 0;
  while (done < f.bytes.size()) {
    const ssize_t n = ::write(fd, f.bytes.data() + done, f.bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    done += static_cast<size_t>(n);
  }
  // mkstemp makes the file 0600: keep the mode of the file replaced, or the
  // usual one of a new file.
  struct stat st;
  fchmod(fd, stat(target.c_str(), &st) == 0 ? (st.st_mode & 07777) : new_file_mode());
  if (fsync(fd) != 0) fail("write failed");
  if (::close(fd) != 0) {
    const std::string why = errno_text();
    ::unlink(tmp.c_str());
    throw data_error(f.path, "write failed: " + why);
  }
  return tmp;
}

void sync_directory(const std::string& dir) {
  const int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    fsync(fd);
    close(fd);
  }
}

}  // namespace

std::string read_all(const std::string& path, const ReadCheck& check) {
  int fd = STDIN_FILENO;
  if (path == "-") {
    if (isatty(STDIN_FILENO))
      throw usage_error("", "no input file given and standard input is a terminal");
  } else {
    fd = open(path.c_str(), O_RDONLY);
    if (fd < 0) throw data_error(path, errno_text());
    struct stat st;
    if (fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
      close(fd);
      throw data_error(path, "is a directory, not a file");
    }
  }
  auto done = [&] {
    if (fd != STDIN_FILENO) close(fd);
  };
  std::string bytes;
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string why = errno_text();
      done();
      throw data_error(path == "-" ? "standard input" : path, "read failed: " + why);
    }
    if (n == 0) break;
    const size_t from = bytes.size();
    bytes.append(buf, static_cast<size_t>(n));
    if (check) {
      try {
        check(bytes, from);
      } catch (...) {
        done();
        throw;
      }
    }
  }
  done();
  return bytes;
}

ReadCheck text_check(const std::string& source) {
  return [source](const std::string& bytes, size_t from) {
    const size_t at = bytes.find('\0', from);
    if (at != std::string::npos)
      throw data_error(source, "byte " + std::to_string(at) + " is NUL: binary data, not text");
  };
}

void check_outputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
  std::vector<std::pair<std::string, FileId>> inputs_seen, outputs_seen;
  for (const auto& in : inputs) {
    FileId id;
    if (in != "-" && identify(in, id)) inputs_seen.push_back({in, id});
  }
  bool stdout_taken = false;
  for (const auto& out : outputs) {
    if (out == "-") {
      if (stdout_taken) throw usage_error(out, "two outputs go to standard output: give one of them a file");
      stdout_taken = true;
      continue;
    }
    if (out.empty()) throw usage_error("", "an output file name is empty");
    if (is_null_device(out)) continue;
    const std::string target = write_target(out);
    check_replaceable(out, target);
    probe_directory(out, target);
    FileId id;
    if (!identify(target, id)) continue;
    for (const auto& [name, other] : inputs_seen)
      if (other == id) throw usage_error(out, "is also an input (" + name + "): write the output elsewhere");
    for (const auto& [name, other] : outputs_seen)
      if (other == id) throw usage_error(out, "names the same file as another output (" + name + ")");
    outputs_seen.push_back({out, id});
    remove_stale_temporaries(target);
  }
}

void write_outputs(const std::vector<OutputFile>& files, const std::vector<std::string>& then_remove) {
  for (const auto& f : files)
    if (f.path == "-" && f.binary && isatty(STDOUT_FILENO))
      throw usage_error("", "refusing to write HDF5 to a terminal: give -o FILE or a pipe");
  std::vector<std::string> targets, temporaries;
  try {
    for (const auto& f : files) {
      if (f.path == "-" || is_null_device(f.path)) continue;
      targets.push_back(write_target(f.path));
      check_replaceable(f.path, targets.back());
      temporaries.push_back(write_temporary(f, targets.back()));
    }
    for (const auto& f : files)
      if (f.path == "-") write_stdout(f);
  } catch (...) {
    for (const auto& t : temporaries) ::unlink(t.c_str());
    throw;
  }
  for (size_t k = 0; k < targets.size(); ++k) {
    if (std::rename(temporaries[k].c_str(), targets[k].c_str()) != 0) {
      const std::string why = errno_text();
      for (size_t j = k; j < temporaries.size(); ++j) ::unlink(temporaries[j].c_str());
      throw data_error(targets[k], "cannot write: " + why);
    }
  }
  for (const auto& path : then_remove) remove_file(path);
  for (const auto& target : targets) sync_directory(directory_of(target));
}

void remove_file(const std::string& path) {
  if (is_null_device(path)) return;
  if (::unlink(path.c_str()) != 0 && errno != ENOENT) throw data_error(path, "cannot remove: " + errno_text());
}

bool is_null_device(const std::string& path) {
  struct stat st, null;
  return path != "-" && stat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode) && stat("/dev/null", &null) == 0 &&
         S_ISCHR(null.st_mode) && st.st_rdev == null.st_rdev;
}

bool file_exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat sa, sb;
  return a != "-" && b != "-" && stat(a.c_str(), &sa) == 0 && stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

bool stderr_is_terminal() { return isatty(STDERR_FILENO); }

}  // namespace gr
