// libFuzzer target: the recorded-pedestrian readers (ETH/UCY obsmat, trajnet++
// ndjson) and the OpenTraj map.xml wall reader. The first byte picks the
// reader; the rest is the file. Any input must parse or throw vomcts::Error,
// and what parses must be consistent: tracks sorted by id, times increasing,
// positions and walls finite and within the scene coordinate limit.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "sim/crowd/recorded.hpp"

namespace {

[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "fuzz_recorded: %s\n", what);
  std::abort();
}

bool in_scene(const vomcts::Vec2& p) {
  // The transform below is the identity: what is read is what the file says.
  return std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= vomcts::limits::kSceneCoordinate &&
         std::abs(p.y()) <= vomcts::limits::kSceneCoordinate;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int reader = data[0] % 3;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    if (reader == 2) {
      for (const vomcts::Segment& s : vomcts::parse_map_xml(text, "fuzz.xml", vomcts::SceneTransform{}))
        if (!in_scene(s.a) || !in_scene(s.b)) broken("a wall outside the scene limit");
      return 0;
    }
    const auto format = reader == 0 ? vomcts::RecordedFormat::obsmat : vomcts::RecordedFormat::trajnet;
    const vomcts::RecordedScene scene =
        vomcts::parse_recorded(text, "fuzz.txt", format, 1.0 / 15.0, vomcts::SceneTransform{});
    if (scene.tracks->empty() || scene.tracks->size() > static_cast<std::size_t>(vomcts::limits::kObstacles))
      broken("track count out of range");
    if (!(scene.annotation_step > 0.0) || !(scene.first_time <= scene.last_time)) broken("bad time base");
    int last_id = -1;
    for (const vomcts::RecordedTrack& tr : *scene.tracks) {
      if (tr.source_id <= last_id) broken("tracks not sorted by id");
      last_id = tr.source_id;
      if (tr.times.empty() || tr.times.size() != tr.positions.size()) broken("track sizes differ");
      for (std::size_t i = 0; i < tr.times.size(); ++i) {
        if (i > 0 && !(tr.times[i] > tr.times[i - 1])) broken("times not increasing");
        if (!in_scene(tr.positions[i])) broken("a position outside the scene limit");
      }
      if (!std::isfinite(vomcts::track_max_speed(tr, 2.0 * scene.annotation_step))) broken("non-finite speed");
    }
  } catch (const vomcts::Error&) {
    // The expected way to reject an input.
  }
  return 0;
}
