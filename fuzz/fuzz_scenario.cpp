// libFuzzer target: the scenario loader. Any input must either load or throw
// vomcts::Error (the one-line "file:line:col: field: what" the CLI prints);
// any other exception, a crash, a sanitizer report, a hang or a memory blow-up
// is a finding. Inputs that load are resolved, written as JSON and stepped a
// few times, so the values the loader accepts are exercised too.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace {

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz_scenario: invariant broken: %s\n", what);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // Relative playback paths resolve against the shipped regression data.
    const vomcts::Scenario s = vomcts::parse_scenario(text, "fuzz.yaml", VOMCTS_FUZZ_DATA_DIR);
    const auto obstacles = vomcts::resolve_obstacles(s, s.episode.seed);
    (void)vomcts::scenario_to_json(s, obstacles).dump();
    // Stepping is the expensive part: only for small worlds.
    if (obstacles.size() > 64 || s.episode.substeps > 50) return 0;
    vomcts::World world(s, s.episode.seed);
    for (int k = 0; k < 3; ++k) {
      const vomcts::Snapshot snap = world.snapshot();
      world.step({s.robot.max_speed, snap.robot.heading + 0.5});
      const auto robot = world.robot();
      check(std::isfinite(robot.position.x()) && std::isfinite(robot.position.y()),
            "robot position finite");
      for (const auto& o : world.obstacles())
        check(std::isfinite(o.position.x()) && std::isfinite(o.position.y()),
              "obstacle position finite");
    }
  } catch (const vomcts::Error&) {
    // The expected way to reject an input.
  }
  return 0;
}
