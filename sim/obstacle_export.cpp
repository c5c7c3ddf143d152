#include "sim/obstacle_export.hpp"

#include <algorithm>
#include <set>

#include "core/error.hpp"
#include "core/params.hpp"

namespace vomcts {

namespace {

/// `text` on one comment line: a newline in a path must not end the comment.
std::string comment_safe(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

void add_row(std::string& csv, int step, const ObstacleState& o, bool removed) {
  csv += std::to_string(step) + ',' + std::to_string(o.id) + ',' + format_real(o.position.x()) + ',' +
         format_real(o.position.y()) + (removed ? ",1\n" : ",0\n");
}

}  // namespace

PlaybackExport export_playback(const EpisodeRecord& r) {
  VOMCTS_CHECK(static_cast<int>(r.steps.size()) == r.summary.steps, "record: holds ", r.steps.size(),
               " of its ", r.summary.steps, " steps (summary.steps): the obstacle motion is not all there");
  for (std::size_t k = 0; k < r.steps.size(); ++k)
    VOMCTS_CHECK(r.steps[k].step == static_cast<int>(k), "record: steps[", k, "].step is ", r.steps[k].step,
                 ", expected ", k);

  PlaybackExport out;
  out.obstacles = static_cast<int>(r.initial_obstacles.size());
  out.steps = static_cast<int>(r.steps.size());
  // format_real writes the shortest text that reads back as the same double,
  // so a replay sees bit-identical positions (and hashes).
  std::string& csv = out.csv;
  csv = "# vomcts export-obstacles: the obstacle motion of an episode record (scenario " +
        comment_safe(r.scenario_file) + ", seed " + std::to_string(r.seed) + ", planner " +
        comment_safe(r.planner) + ")\n";
  csv += "# removed 1: the obstacle moves here in this step and is removed at its end\n";
  csv += "step,id,x,y,removed\n";
  std::set<int> present;
  for (const ObstacleState& o : r.initial_obstacles) {
    add_row(csv, 0, o, false);
    present.insert(o.id);
  }
  // A playback file replays the obstacles present at step 0 only (the
  // reader skips an id whose first row is later): exporting one that enters
  // later would give a replay without it, silently.
  const std::set<int> at_start = present;
  VOMCTS_CHECK(!at_start.empty(), "record: no obstacle at step 0: a playback file replays only the obstacles "
               "present at the start, so there is nothing to export");
  auto check_at_start = [&](const ObstacleState& o, int step) {
    VOMCTS_CHECK(at_start.count(o.id) > 0, "record: obstacle ", o.id, " enters at step ", step,
                 " (after the start): a playback file replays only the obstacles present at step 0, so "
                 "the replay would lose it and differ; this record cannot be exported");
  };
  for (const StepRecord& s : r.steps) {
    std::set<int> after;
    for (const ObstacleState& o : s.obstacles) {
      check_at_start(o, s.step + 1);
      add_row(csv, s.step + 1, o, false);
      after.insert(o.id);
    }
    for (const ObstacleState& o : s.removed) {
      check_at_start(o, s.step + 1);
      add_row(csv, s.step + 1, o, true);
    }
    out.removals += static_cast<int>(s.removed.size());
    if (!r.removals_known)
      for (int id : present)
        if (!after.count(id)) ++out.removals_without_last_move;
    present = std::move(after);
  }

  if (!r.initial_obstacles.empty()) {
    const ObstacleState& first = r.initial_obstacles.front();
    const auto all = [&](auto same) { return std::all_of(r.initial_obstacles.begin(), r.initial_obstacles.end(), same); };
    if (all([&](const ObstacleState& o) { return o.radius == first.radius; })) out.radius = first.radius;
    if (all([&](const ObstacleState& o) { return o.max_speed == first.max_speed; })) out.max_speed = first.max_speed;
  }
  return out;
}

}  // namespace vomcts
