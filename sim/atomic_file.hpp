#pragma once
// Output files are written whole or not at all: a temporary file in the same
// folder, flushed, then renamed over the target (rename is atomic on POSIX).
#include <string>

namespace vomcts {

/// Writes `content` to `path` atomically; throws vomcts::Error naming the path.
void write_file_atomically(const std::string& path, const std::string& content);

/// Reads a whole regular file; throws vomcts::Error naming the path when it is
/// missing, a directory, unreadable, or larger than `max_bytes`.
std::string read_text_file(const std::string& path, std::size_t max_bytes = 512u << 20);

}  // namespace vomcts
