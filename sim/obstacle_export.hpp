#pragma once
// A record's obstacle motion written out as a playback CSV (docs/scenarios.md),
// so an episode can be replayed with the same obstacles and no behaviour code:
// run the scenario with `obstacles: [{playback: OUT.csv, radius, max_speed}]`
// and the same seed and planner, and outcome and episode hash come back.
#include <optional>
#include <string>

#include "sim/record.hpp"

namespace vomcts {

/// What export_playback() wrote, for the command to report.
struct PlaybackExport {
  std::string csv;       ///< the file's text: step,id,x,y,removed rows
  int obstacles = 0;     ///< obstacles present at t = 0 (the ones a playback file replays)
  int steps = 0;         ///< recorded steps (rows run from step 0 to steps)
  int removals = 0;      ///< obstacles removed at a step end, written with their last move
  /// Obstacles that disappear in a record without `removed` (written by an
  /// earlier version): whether they moved in their last step is unknown, so
  /// their rows end at their last recorded position and a replay removes them
  /// before that step instead (docs/record.md).
  int removals_without_last_move = 0;
  /// The radius and max_speed every obstacle shares, when they do: a
  /// playback entry gives all its obstacles one of each.
  std::optional<double> radius, max_speed;
};

/// The playback CSV of `record`'s obstacles: the initial positions at step 0,
/// then each step's end positions at step k + 1; obstacles removed at a step
/// end get one last row at their removal position, marked removed. Throws
/// vomcts::Error when the record has no steps to export (a summary-only
/// record), its steps are not numbered 0, 1, 2, ..., or an obstacle is not
/// there at step 0 (it enters later, as recorded people do, or nobody is
/// there): a playback file replays only the obstacles present at the start.
PlaybackExport export_playback(const EpisodeRecord& record);

}  // namespace vomcts
