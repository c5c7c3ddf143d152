#pragma once
// Output files are written whole or not at all: a temporary file in the same
// folder, written, then renamed over the target (rename is atomic on POSIX).
// This protects against a failing or killed process, not a power cut (no fsync).
// Line files (jsonl) grow by whole lines through append_line().
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace vomcts {

/// The file an atomic write of `path` replaces: `path` itself, or, when it
/// is a symbolic link, the file it names (the link stays a link). Throws
/// vomcts::Error naming `path` when that exists and is not a regular file: a
/// folder, a device such as /dev/null, a pipe or a socket would be swapped
/// for a regular file by the rename.
std::string replaceable_output(const std::string& path);

/// Writes `content` to `path` atomically (to the file a symbolic link names);
/// throws vomcts::Error naming the path. An existing target keeps its mode
/// and (where permitted: as root, or a group we are in) its owner and group.
/// Refused, before anything is written: a target we may not write (a 0444
/// file stays as it is, as with any other program), and a target with more
/// than one hard link (the rename would split the links: the other names
/// would keep the old content).
void write_file_atomically(const std::string& path, const std::string& content);
/// The checks write_file_atomically makes of an existing target (writable,
/// one link), for commands that must refuse before doing any work
/// (`vomcts test --update`). A missing `path` passes.
void check_replaceable_file(const std::string& path);

/// The outputs of one command, made visible together or not at all: stage()
/// writes each file to a temporary beside its target (creating missing
/// folders); commit() renames them all into place and then removes the files
/// given to remove_on_commit(). Destroyed without commit() (an error anywhere
/// in between), it removes its temporaries and the folders it created: every
/// pre-existing file is left exactly as it was and nothing new remains.
class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  /// Creates `folder` and its missing parents now (removed again on rollback).
  void make_folder(const std::string& folder);
  void stage(const std::string& path, const std::string& content);
  void remove_on_commit(const std::string& path);
  void commit();

 private:
  struct Staged {
    std::string tmp, target;
  };
  std::vector<Staged> staged_;
  std::vector<std::string> created_folders_;  // deepest first
  std::vector<std::string> to_remove_;
  bool committed_ = false;
};

/// Appends `line` and a newline to `path` (created if missing) in one
/// O_APPEND write: readers never see half a line from a finished call, and a
/// failed write is truncated away. `line` must not contain a newline.
void append_line(const std::string& path, const std::string& line);

/// Reads a whole regular file (or a pipe); throws vomcts::Error naming the path when it is
/// missing, a directory, a device, unreadable, or larger than `max_bytes`.
std::string read_text_file(const std::string& path, std::size_t max_bytes = std::size_t{512} << 20);
/// The same checks and errors, but the file is handed to `on_chunk` piece by
/// piece (64 KiB) instead of being held whole: for readers that stream.
void read_file_chunks(const std::string& path, std::size_t max_bytes,
                      const std::function<void(std::string_view)>& on_chunk);

}  // namespace vomcts
