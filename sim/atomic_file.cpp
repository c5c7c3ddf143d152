#include "sim/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>
#include <ios>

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

namespace {

/// Writes `content` to a fresh temporary beside `path` (the resolved target)
/// with the target's mode and owner when it exists; returns its name.
void check_existing_target(const std::string& path, const struct stat& old) {
  {
    // No write bit at all reads as "keep this" also for root, whom access() lets write.
    VOMCTS_CHECK(::access(path.c_str(), W_OK) == 0 && (old.st_mode & 0222) != 0, path,
                 ": exists and is not writable (mode ",
                 detail::concat(std::oct, old.st_mode & 07777), "): not replaced");
    VOMCTS_CHECK(old.st_nlink <= 1, path, ": has ", old.st_nlink,
                 " hard links; replacing it would leave the other names with the old content, "
                 "so it is not replaced (write elsewhere, or remove the other links)");
  }
}

std::string write_temporary(const std::string& path, const std::string& content) {
  struct stat old {};
  const bool exists = ::stat(path.c_str(), &old) == 0;
  if (exists) check_existing_target(path, old);
  // A name of its own per process and call: concurrent writers of the same
  // target never share a temporary file, and a killed writer's leftover
  // (".tmp.<pid>.<n>") never shadows the target.
  static std::atomic<unsigned> counter{0};
  const std::string tmp = detail::concat(path, ".tmp.", ::getpid(), ".", counter++);
  Fd f;
  f.fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  VOMCTS_CHECK(f.fd >= 0, path, ": cannot write: ", std::strerror(errno));
  auto fail = [&](const char* what, int err) {
    ::unlink(tmp.c_str());
    throw Error(detail::concat(path, ": ", what, ": ", std::strerror(err)));
  };
  if (exists) {
    // Owner first: chown may clear set-id bits that fchmod then restores.
    if (::fchown(f.fd, old.st_uid, old.st_gid) != 0) (void)!::fchown(f.fd, static_cast<uid_t>(-1), old.st_gid);
    if (::fchmod(f.fd, old.st_mode & 07777) != 0) fail("cannot keep the mode", errno);
  }
  if (!write_all(f.fd, content.data(), content.size())) fail("write failed", errno);
  const int fd = f.fd;
  f.fd = -1;
  if (::close(fd) != 0) fail("write failed", errno);
  return tmp;
}

}  // namespace

void check_replaceable_file(const std::string& requested) {
  const std::string path = replaceable_output(requested);
  struct stat old {};
  if (::stat(path.c_str(), &old) == 0) check_existing_target(path, old);
}

void write_file_atomically(const std::string& requested, const std::string& content) {
  OutputSet out;
  out.stage(requested, content);
  out.commit();
}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ignored;
  for (const Staged& s : staged_) ::unlink(s.tmp.c_str());
  for (const std::string& d : created_folders_) std::filesystem::remove(d, ignored);  // if empty
}

void OutputSet::make_folder(const std::string& folder) {
  namespace fs = std::filesystem;
  std::vector<fs::path> missing;  // deepest first
  std::error_code ec;
  for (fs::path p = fs::path(folder); !p.empty() && !fs::exists(p, ec); p = p.parent_path())
    missing.push_back(p);
  fs::create_directories(folder, ec);
  for (const fs::path& p : missing) created_folders_.push_back(p.string());
  VOMCTS_CHECK(!ec && fs::is_directory(folder, ec), folder, ": ",
               ec ? ec.message() : std::string("cannot create the folder"));
}

void OutputSet::stage(const std::string& requested, const std::string& content) {
  const std::string path = replaceable_output(requested);
  for (const Staged& s : staged_)
    VOMCTS_CHECK(s.target != path, requested, ": written twice by one command");
  staged_.push_back({write_temporary(path, content), path});
}

void OutputSet::remove_on_commit(const std::string& path) { to_remove_.push_back(path); }

void OutputSet::commit() {
  for (std::size_t k = 0; k < staged_.size(); ++k) {
    if (std::rename(staged_[k].tmp.c_str(), staged_[k].target.c_str()) != 0) {
      const int err = errno;
      // The renamed ones are complete new files; the rest are dropped.
      for (std::size_t j = k; j < staged_.size(); ++j) ::unlink(staged_[j].tmp.c_str());
      committed_ = true;
      throw Error(detail::concat(staged_[k].target, ": cannot rename into place: ",
                                 std::strerror(err)));
    }
  }
  committed_ = true;
  std::error_code ignored;
  for (const std::string& p : to_remove_) std::filesystem::remove(p, ignored);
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

void read_file_chunks(const std::string& path, std::size_t max_bytes,
                      const std::function<void(std::string_view)>& on_chunk) {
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
  std::size_t total = 0;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    VOMCTS_CHECK(n >= 0, path, ": read error: ", std::strerror(errno));
    if (n == 0) break;
    total += static_cast<std::size_t>(n);
    VOMCTS_CHECK(total <= max_bytes, path, ": too large (more than ", max_bytes, " bytes)");
    on_chunk(std::string_view(buf, static_cast<std::size_t>(n)));
  }
}

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  std::string text;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<std::uintmax_t>(st.st_size) <= max_bytes)
    text.reserve(static_cast<std::size_t>(st.st_size));
  read_file_chunks(path, max_bytes, [&](std::string_view chunk) { text.append(chunk); });
  return text;
}

}  // namespace vomcts
