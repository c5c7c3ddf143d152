#pragma once
// Output files are written whole or not at all: a temporary file in the same
// folder, written, then renamed over the target (rename is atomic on POSIX).
// This protects against a failing or killed process, not a power cut (no fsync).
// Line files (jsonl) grow by whole lines through append_line().
#include <cstddef>
#include <string>

namespace vomcts {

/// The file an atomic write of `path` replaces: `path` itself, or, when it
/// is a symbolic link, the file it names (the link stays a link). Throws
/// vomcts::Error naming `path` when that exists and is not a regular file: a
/// folder, a device such as /dev/null, a pipe or a socket would be swapped
/// for a regular file by the rename.
std::string replaceable_output(const std::string& path);

/// Writes `content` to `path` atomically (to the file a symbolic link names);
/// throws vomcts::Error naming the path.
void write_file_atomically(const std::string& path, const std::string& content);

/// Appends `line` and a newline to `path` (created if missing) in one
/// O_APPEND write: readers never see half a line from a finished call, and a
/// failed write is truncated away. `line` must not contain a newline.
void append_line(const std::string& path, const std::string& line);

/// Reads a whole regular file (or a pipe); throws vomcts::Error naming the path when it is
/// missing, a directory, a device, unreadable, or larger than `max_bytes`.
std::string read_text_file(const std::string& path, std::size_t max_bytes = 512u << 20);

}  // namespace vomcts
