// Output files: written whole or not at all, lines appended whole; input files:
// every way a path can be wrong is a one-line vomcts::Error naming it.
#include "sim/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/error.hpp"

namespace vomcts {
namespace {

namespace fs = std::filesystem;

struct Dir {
  fs::path path = fs::temp_directory_path() / ("vomcts_atomic_" + std::to_string(::getpid()));
  Dir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Dir() { fs::remove_all(path); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

/// Runs `body` in a child process whose files may not grow past `limit`
/// bytes (RLIMIT_FSIZE: works for root too); returns the child's exit code.
int with_file_size_limit(rlim_t limit, const std::function<int()>& body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead of killing us
    const rlimit rl{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &rl);
    std::_Exit(body());
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

TEST(AtomicWrite, ReplacesWholeAndLeavesNoTemporary) {
  Dir d;
  const std::string target = (d.path / "out.json").string();
  write_file_atomically(target, "first");
  write_file_atomically(target, "second, longer");
  EXPECT_EQ(slurp(target), "second, longer");
  EXPECT_EQ(d.names(), std::vector<std::string>{"out.json"});
}

TEST(AtomicWrite, FailedWriteLeavesTheOldFileAndNoPartialOne) {
  Dir d;
  const std::string target = (d.path / "out.json").string();
  write_file_atomically(target, "old");
  const int code = with_file_size_limit(100, [&] {
    try {
      write_file_atomically(target, std::string(10000, 'x'));
      return 1;  // must not succeed
    } catch (const Error& e) {
      return std::string(e.what()).find(target + ": write failed") == 0 ? 0 : 2;
    }
  });
  EXPECT_EQ(code, 0);
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(d.names(), std::vector<std::string>{"out.json"});
  // And with no old file, nothing at all remains.
  const std::string fresh = (d.path / "fresh.json").string();
  EXPECT_EQ(with_file_size_limit(100, [&] {
              try {
                write_file_atomically(fresh, std::string(10000, 'x'));
              } catch (const Error&) {
                return 0;
              }
              return 1;
            }),
            0);
  EXPECT_EQ(d.names(), std::vector<std::string>{"out.json"});
}

TEST(AtomicWrite, BadTargetsAreNamed) {
  Dir d;
  EXPECT_EQ(error_of([&] { write_file_atomically((d.path / "no/such/dir/x.json").string(), "x"); }),
            (d.path / "no/such/dir/x.json").string() + ": cannot write: No such file or directory");
  EXPECT_EQ(error_of([&] { write_file_atomically(d.path.string(), "x"); }),
            d.path.string() + ": is a directory");
  EXPECT_TRUE(d.names().empty());
}

TEST(AppendLine, WholeLinesFromConcurrentWriters) {
  Dir d;
  const std::string target = (d.path / "rows.jsonl").string();
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 200; ++i)
        append_line(target, "{\"writer\": " + std::to_string(t) + ", \"row\": " + std::to_string(i) +
                                ", \"pad\": \"" + std::string(100, 'a' + t) + "\"}");
    });
  for (auto& th : threads) th.join();
  std::istringstream in(slurp(target));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const char pad = line.at(line.size() - 3);
    EXPECT_EQ(line.size(), line.find("\"pad\": \"") + 8 + 100 + 2) << line;
    EXPECT_EQ(line.find(std::string(100, pad)), line.size() - 102) << line;
  }
  EXPECT_EQ(n, 800);
}

TEST(AppendLine, FailedAppendIsUndoneAndNewlinesRefused) {
  Dir d;
  const std::string target = (d.path / "rows.jsonl").string();
  append_line(target, "kept");
  EXPECT_EQ(with_file_size_limit(50, [&] {
              try {
                append_line(target, std::string(500, 'y'));
              } catch (const Error& e) {
                return std::string(e.what()).find(": append failed:") != std::string::npos ? 0 : 2;
              }
              return 1;
            }),
            0);
  EXPECT_EQ(slurp(target), "kept\n");
  EXPECT_NE(error_of([&] { append_line(target, "two\nlines"); }).find("must not contain a newline"),
            std::string::npos);
  EXPECT_EQ(slurp(target), "kept\n");
}

TEST(ReadTextFile, EveryBadPathIsNamed) {
  Dir d;
  const std::string missing = (d.path / "missing.yaml").string();
  EXPECT_EQ(error_of([&] { read_text_file(missing); }), missing + ": no such file");
  EXPECT_EQ(error_of([&] { read_text_file(d.path.string()); }), d.path.string() + ": is a directory, not a file");
  EXPECT_EQ(error_of([&] { read_text_file("/dev/zero"); }), "/dev/zero: not a regular file");
  const fs::path big = d.path / "big.yaml";
  std::ofstream(big).put('x');
  fs::resize_file(big, 3000);  // sparse: no time or disk spent
  EXPECT_EQ(error_of([&] { read_text_file(big.string(), 2000); }),
            big.string() + ": too large (3000 bytes, limit 2000)");
  EXPECT_EQ(read_text_file(big.string(), 3000).size(), 3000u);
  EXPECT_EQ(error_of([&] { read_text_file(missing + "/below"); }), missing + "/below: no such file");
}

TEST(ReadTextFile, UnreadableFileIsNamed) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "running as root: permissions do not stop root from reading (the CLI test "
                    "drops the capability with setpriv instead)";
  Dir d;
  const fs::path p = d.path / "secret.yaml";
  std::ofstream(p) << "name: x\n";
  fs::permissions(p, fs::perms::none);
  EXPECT_EQ(error_of([&] { read_text_file(p.string()); }), p.string() + ": cannot read: Permission denied");
}

}  // namespace
}  // namespace vomcts
