#include "sim/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"

namespace vomcts {

namespace {

/// Writes all of `data` to `fd`, retrying on EINTR and short writes.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/// Closes on scope exit.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string replaceable_output(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  VOMCTS_CHECK(!path.empty(), "an output path is empty");
  VOMCTS_CHECK(!fs::is_directory(path, ec), path, ": is a directory");
  fs::path target(path);
  if (fs::is_symlink(target, ec)) {
    target = fs::weakly_canonical(target, ec);
    VOMCTS_CHECK(!ec, path, ": cannot follow the link: ", ec.message());
  }
  const fs::file_status st = fs::status(target, ec);
  VOMCTS_CHECK(!fs::exists(st) || fs::is_regular_file(st), path,
               ": exists and is not a regular file (a device, pipe or socket); outputs are "
               "replaced whole, so name a file");
  return target.string();
}

void write_file_atomically(const std::string& requested, const std::string& content) {
  const std::string path = replaceable_output(requested);
  // A name of its own per process and call: concurrent writers of the same
  // target never share a temporary file, and a killed writer's leftover
  // (".tmp.<pid>.<n>") never shadows the target.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = detail::concat(path, ".tmp.", ::getpid(), ".", counter++);
  Fd f;
  f.fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  VOMCTS_CHECK(f.fd >= 0, path, ": cannot write: ", std::strerror(errno));
  if (!write_all(f.fd, content.data(), content.size())) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw Error(detail::concat(path, ": write failed: ", std::strerror(err)));
  }
  const int fd = f.fd;
  f.fd = -1;
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw Error(detail::concat(path, ": write failed: ", std::strerror(err)));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw Error(detail::concat(path, ": cannot rename into place: ", std::strerror(err)));
  }
}

void append_line(const std::string& path, const std::string& line) {
  VOMCTS_CHECK(line.find('\n') == std::string::npos, path, ": a record line must not contain a newline");
  Fd f;
  f.fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0666);
  VOMCTS_CHECK(f.fd >= 0, path, ": cannot append: ", std::strerror(errno));
  struct stat st {};
  VOMCTS_CHECK(::fstat(f.fd, &st) == 0 && S_ISREG(st.st_mode), path, ": not a regular file");
  const std::string whole = line + "\n";
  // One write() call in the common case: with O_APPEND the line lands whole
  // at the end even with other appenders. A short write (disk full) is undone.
  if (!write_all(f.fd, whole.data(), whole.size())) {
    const int err = errno;
    if (::ftruncate(f.fd, st.st_size) != 0) {
      throw Error(detail::concat(path, ": append failed (", std::strerror(err),
                                 ") and the partial line could not be removed"));
    }
    throw Error(detail::concat(path, ": append failed: ", std::strerror(err)));
  }
}

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    VOMCTS_CHECK(errno != ENOENT && errno != ENOTDIR, path, ": no such file");
    throw Error(detail::concat(path, ": cannot read: ", std::strerror(errno)));
  }
  VOMCTS_CHECK(!S_ISDIR(st.st_mode), path, ": is a directory, not a file");
  // Devices (/dev/zero never ends) and sockets are refused; pipes (/dev/stdin,
  // <(...)) are read up to the limit.
  VOMCTS_CHECK(S_ISREG(st.st_mode) || S_ISFIFO(st.st_mode), path, ": not a regular file");
  VOMCTS_CHECK(!S_ISREG(st.st_mode) || static_cast<std::uintmax_t>(st.st_size) <= max_bytes, path,
               ": too large (", st.st_size, " bytes, limit ", max_bytes, ")");
  Fd f;
  f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  VOMCTS_CHECK(f.fd >= 0, path, ": cannot read: ", std::strerror(errno));
  std::string text;
  if (S_ISREG(st.st_mode)) text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    VOMCTS_CHECK(n >= 0, path, ": read error: ", std::strerror(errno));
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    VOMCTS_CHECK(text.size() <= max_bytes, path, ": too large (more than ", max_bytes, " bytes)");
  }
  return text;
}

}  // namespace vomcts
