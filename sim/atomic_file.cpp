#include "sim/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace vomcts {

void write_file_atomically(const std::string& path, const std::string& content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  VOMCTS_CHECK(!fs::is_directory(target), path, ": is a directory");
  const fs::path tmp = target.string() + ".tmp";
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    VOMCTS_CHECK(f, path, ": cannot write: ", std::strerror(errno));
    const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() &&
                    std::fflush(f) == 0;
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) {
      std::remove(tmp.c_str());
      throw Error(detail::concat(path, ": write failed"));
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error(detail::concat(path, ": cannot rename into place: ", ec.message()));
  }
}

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(path, ec);
  VOMCTS_CHECK(!ec && fs::exists(status), path, ": no such file");
  VOMCTS_CHECK(!fs::is_directory(status), path, ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  VOMCTS_CHECK(in, path, ": cannot read: ", std::strerror(errno));
  if (fs::is_regular_file(status)) {
    const auto size = fs::file_size(path, ec);
    VOMCTS_CHECK(!ec && size <= max_bytes, path, ": too large (", size, " bytes, limit ",
                 max_bytes, ")");
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  VOMCTS_CHECK(!in.bad(), path, ": read error");
  return buf.str();
}

}  // namespace vomcts
