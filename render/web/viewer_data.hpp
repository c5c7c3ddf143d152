#pragma once
// The browser replay viewer (docs/viewer.md): what `vomcts view` puts into a
// page. A record becomes a compact JSON episode (numbers rounded to what a
// screen shows, one table of obstacle kinds and radii, per-frame flat arrays);
// the page template (render/web/viewer.html with its script, style and uPlot,
// inlined at build time) gets one data block with one or two episodes.
// Everything is checked here, before a byte of HTML exists: a record the page
// could not draw faithfully is an error naming the record and the field.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/record.hpp"

namespace vomcts::web {

/// The most obstacle states (obstacles present, summed over the frames) one
/// page holds: 10x the 1,000-step, 100-obstacle episode the viewer is sized
/// for (about 3 MB of page); beyond it the page would be too slow to load.
inline constexpr std::size_t kMaxObstacleStates = 1'000'000;
/// The most frames (steps + 1) one page holds.
inline constexpr std::size_t kMaxFrames = 100'000;

/// Rounding of what the page draws: positions and radii to 1 mm, velocities
/// to 1 mm/s, headings to 0.1 mrad (a pixel of a 1000 px view of a 10 m map
/// is 10 mm). Exact values stay in the record; comparisons use them.
inline constexpr double kPositionStep = 1e-3;  ///< m
inline constexpr double kHeadingStep = 1e-4;   ///< rad
/// The largest magnitude of a drawn number (m, m/s, rad): a record's map is
/// metres to kilometres across; 1e6 is far beyond and keeps mm counts exact.
inline constexpr double kMaxCoordinate = 1e6;

/// Throws vomcts::Error naming the field when the page could not draw
/// `record` faithfully: a non-finite or out-of-range number (positions,
/// headings, radii, velocities, walls, the map, dt), a record written by a
/// newer vomcts than this one (another format version), or one larger than
/// kMaxFrames / kMaxObstacleStates.
void check_viewable(const EpisodeRecord& record);

/// The episode as the page reads it (check_viewable first). `label` names it
/// on the page (the record's path).
nlohmann::json episode_data(const EpisodeRecord& record, const std::string& label);

/// The first frame (0 = the initial state, k + 1 = after step k) at which two
/// records differ: in the state (robot pose, obstacle ids and positions,
/// exactly) or in the decision taken from it (the executed action, or one
/// record having ended). nullopt when they are the same episode.
std::optional<int> first_difference(const EpisodeRecord& a, const EpisodeRecord& b);

/// Throws vomcts::Error unless `a` and `b` are episodes of one scenario and
/// seed (same resolved scenario, same seed), naming both labels.
void check_comparable(const EpisodeRecord& a, const std::string& label_a, const EpisodeRecord& b,
                      const std::string& label_b);

/// The data of a compare page: check_comparable, both episodes and the
/// first difference. `generator` names the vomcts that wrote it.
nlohmann::json compare_data(const EpisodeRecord& a, const std::string& label_a, const EpisodeRecord& b,
                            const std::string& label_b, const std::string& generator);

/// The page: the built-in template with `data` ({"kind": "replay" |
/// "compare", "episodes": [...], ...}) as its one JSON block, written so no
/// text in it (a scenario name, a warning) can end the script element.
std::string page_html(const nlohmann::json& data);

/// The sweep dashboard (`vomcts report DIR --html`): `data` holds the sweep's
/// info, summary.csv's text, the figures and the episode rows.
std::string dashboard_html(const nlohmann::json& data);

/// `bytes` in base64 (RFC 4648), for figures inlined as data: URLs.
std::string base64(std::string_view bytes);

}  // namespace vomcts::web
