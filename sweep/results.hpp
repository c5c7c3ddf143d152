#pragma once
// DIR/episodes.jsonl: one JSON object per finished episode, one line each
// (docs/experiments.md lists the fields). Lines are appended with a single
// write(2) each, so a killed sweep leaves at most its last line torn; readers
// detect that (no newline, or not JSON) and resume redoes that cell.
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/record.hpp"
#include "sweep/spec.hpp"

namespace vomcts {

inline constexpr const char* kEpisodesFile = "episodes.jsonl";
inline constexpr const char* kSweepInfoFile = "sweep.json";

/// The row for a finished episode: the cell (key, config, labels, grid,
/// params, seed), the record's summary, per-step planning times in ns, and
/// the record file (relative to the output folder) when records are kept.
nlohmann::json episode_row(const Cell& cell, const EpisodeRecord& record,
                           const std::string& record_file);

/// A row's metrics: its "metrics" object, or for a row written before the
/// metric set, what its other fields support (outcome, collision body, path
/// length, planning times); the rest stay absent. Throws vomcts::Error
/// naming `where` on a malformed field.
EpisodeMetrics row_metrics(const nlohmann::json& row, const std::string& where);

/// Empty when `row` has every field a finished episode's row has had since
/// the first version (so resume may count it done), else what is missing or
/// of the wrong type, e.g. "field 'outcome' missing".
std::string unfinished_row_problem(const nlohmann::json& row);

/// The outcome of a failed cell's row (error_row): not an episode outcome.
inline constexpr const char* kErrorOutcome = "error";

/// The row for a cell whose episode failed (its planner threw, its plugin
/// was missing...): the cell's fields, outcome "error", the message and a
/// command that reruns the cell alone. Report counts it as failed, resume
/// skips it unless told to retry failed cells.
nlohmann::json error_row(const Cell& cell, const std::string& message);

/// Whether `row` is an error_row.
bool is_error_row(const nlohmann::json& row);

/// Empty when every field `report`, `merge` and `compare` read from a row
/// has its type (strings, a seed in [0, kMaxSeed], numbers in planning_ns),
/// else which field is wrong and how. Absent fields are not checked here.
std::string row_field_problem(const nlohmann::json& row);

/// The group of a cell key ("scenario/planner/grid/seed" -> "scenario/planner/grid").
std::string key_group(const std::string& key);

/// A group of cells whose rows are not all finished episodes.
struct GroupGap {
  std::string group;  ///< key_group of its cells
  int expected = 0;   ///< cells of the spec (0 when sweep.json does not say)
  int missing = 0;    ///< cells with no row
  int failed = 0;     ///< cells with an error row
};
/// The groups with missing or failed cells: `expected_groups` is sweep.json's
/// "groups" (group -> cells; null when absent: then only failures are found).
std::vector<GroupGap> group_gaps(const nlohmann::json& expected_groups,
                                 const std::vector<nlohmann::json>& rows);

/// A row's grid point as "k=v,k=v" (keys in order; "" for none).
std::string row_grid_key(const nlohmann::json& row);

/// The rows of an episodes.jsonl file.
struct RowsFile {
  std::vector<nlohmann::json> rows;
  std::vector<int> lines;        ///< 1-based line number of each row
  std::uintmax_t valid_bytes = 0;  ///< length of the prefix of whole, valid lines
  bool torn_tail = false;        ///< the last line was cut short (killed mid-write)
};

/// Parses episodes.jsonl text. A last line without its newline, or that is
/// not a JSON object with a "key", is a torn tail (flagged, left out); a bad
/// line anywhere else, a row whose fields have the wrong type
/// (row_field_problem) or a key that appears twice throws vomcts::Error
/// naming `name:line`.
RowsFile parse_rows(const std::string& text, const std::string& name);
/// Reads `path` line by line (the text is never held whole), with the same
/// rules as parse_rows; a missing file has no rows.
RowsFile read_rows(const std::string& path);

/// What resume and `--dry-run` need of a row: ~150 bytes instead of the
/// row's ~10 KB as JSON, so a folder of 10^6 rows resumes in ~0.3 GB.
struct RowStub {
  std::string key;
  std::string config;      ///< "" when the row has none
  std::string unfinished;  ///< unfinished_row_problem(row): "" for a finished episode's row
  bool failed = false;     ///< an error_row (then `unfinished` is "")
  int line = 0;            ///< 1-based
};

/// A rows file as stubs: the same lines, torn tail and errors as read_rows.
struct RowIndex {
  std::vector<RowStub> rows;
  std::uintmax_t valid_bytes = 0;
  bool torn_tail = false;
};
RowIndex read_row_index(const std::string& path);

/// Appends rows to episodes.jsonl from any thread. While open it holds an
/// exclusive lock on the file, so two sweeps never write one folder; opening
/// cuts off a torn tail, so the next line starts clean.
class RowAppender {
 public:
  explicit RowAppender(const std::string& path);
  ~RowAppender();
  RowAppender(const RowAppender&) = delete;
  RowAppender& operator=(const RowAppender&) = delete;

  /// The rows found on opening, as stubs (torn tail already removed).
  const RowIndex& existing() const { return existing_; }
  /// Rewrites the file without the rows whose key is in `keys` (resume
  /// retrying failed cells): into a new file beside it, locked before it
  /// replaces the old one, so no other sweep can slip in. existing() then
  /// lists the rows kept.
  void drop_rows(const std::vector<std::string>& keys);
  /// Appends one line (one write(2)); throws vomcts::Error on an I/O error.
  void append(const nlohmann::json& row);
  /// Test hook standing in for kill -9 mid-write: writes the first half of
  /// the row's line and ends the process at once (exit code 137).
  [[noreturn]] void append_torn_and_exit(const nlohmann::json& row);

 private:
  void write_all(const std::string& bytes);
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
  RowIndex existing_;
};

/// Rows sorted by key, each with the fields that vary between identical runs
/// (timings, version, record path) removed: what "the same results" means.
std::vector<nlohmann::json> comparable_rows(std::vector<nlohmann::json> rows);

}  // namespace vomcts
