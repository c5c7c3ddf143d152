#pragma once
// Runs a sweep's cells on worker threads into DIR/episodes.jsonl, skipping
// the cells already there (resume). Each worker builds its own planner per
// episode through the registry, so threads share only const scenarios.
#include <string>

#include "sweep/spec.hpp"

namespace vomcts {

struct SweepOptions {
  std::string out_dir;        ///< created when missing
  int jobs = 0;               ///< worker threads; 0: every core
  int shard_index = 1;        ///< 1-based
  int shard_count = 1;
  bool progress = true;       ///< draw a progress bar (only when stderr is a terminal)
  long test_abort_after = -1; ///< test hook: after this many new rows, tear the next line and exit(137)
  bool fail_fast = false;     ///< stop at the first failing cell (throw) instead of recording it
  bool retry_failed = false;  ///< rerun the cells whose rows are error rows (else they count as done)
};

struct SweepStats {
  int cells = 0;          ///< cells of this shard
  int already_done = 0;   ///< found in episodes.jsonl
  int ran = 0;            ///< run now (failed ones included)
  int failed = 0;         ///< of those, cells that failed: an error row each
  int failed_before = 0;  ///< error rows found and kept (not retried)
  int stale_rows = 0;     ///< rows in the file that no cell of this spec has
  bool torn_tail_redone = false;
  double seconds = 0.0;   ///< wall time of the run
};

/// Runs every pending cell of the shard. Writes DIR/sweep.json (what the
/// report needs of the spec) and appends to DIR/episodes.jsonl. A cell whose
/// episode fails (its planner throws...) gets an error row (error_row: the
/// message and how to rerun it) and the sweep goes on; with fail_fast the
/// first failure throws instead, naming the cell and how to rerun it. Throws
/// vomcts::Error when a row of the file was made with other settings for the
/// same key; rows written until then stay, so a rerun resumes.
SweepStats run_sweep(const Sweep& sweep, const SweepOptions& options);

/// sweep.json content: name, spec path, scenario and planner labels, report settings.
std::string sweep_info_json(const Sweep& sweep);

}  // namespace vomcts
