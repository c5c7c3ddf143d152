// Drawing an episode as it runs: the episode loop's step observer is called
// once for the initial state and once per recorded step, in order, and the
// frames drawn from it while the episode runs are the frames of the finished
// record, byte for byte.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "render/replay.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"

namespace vomcts::render {
namespace {

[[maybe_unused]] const int kNoDisplay = [] { return unsetenv("DISPLAY"); }();

/// Heads for the goal at full speed, turning at most its turn rate, and
/// reports three root actions with Q values and a VO interval, so the tree
/// and vo overlays have something to draw.
class GoalSeeker final : public Planner {
 public:
  const std::string& name() const override { return name_; }
  PlanResult plan(const Snapshot& s, Rng&) override {
    const Vec2 to_goal = s.spec().goal - s.robot.position;
    const double want = std::atan2(to_goal.y(), to_goal.x());
    const double turn = std::clamp(angle_diff(want, s.robot.heading), -s.max_turn(), s.max_turn());
    PlanResult r;
    r.action = {s.robot.max_speed, s.robot.heading + turn};
    r.stats.vo_computed = true;
    r.stats.safe_forward = {{s.robot.heading - 0.5, s.robot.heading + 0.2}};
    for (int i = -1; i <= 1; ++i)
      r.stats.root_actions.push_back({{s.robot.max_speed, s.robot.heading + 0.4 * i}, 0.1 * i, 5});
    return r;
  }

 private:
  std::string name_ = "goal_seeker";
};

Scenario paper_scenario() {
  return load_scenario(std::string(VOMCTS_SOURCE_DIR) + "/scenarios/paper.yaml");
}

struct Call {
  int step;            ///< the step handed over, -1 for the initial state
  std::size_t kept;    ///< record.steps.size() at the call
  int summary_steps;   ///< record.summary.steps at the call
};

std::vector<Call> observe(bool keep_steps, EpisodeRecord& result) {
  const Scenario scenario = paper_scenario();
  GoalSeeker planner;
  RunOptions options;
  options.seed = 3;
  options.max_steps = 12;
  options.keep_steps = keep_steps;
  std::vector<Call> calls;
  options.on_step = [&](const EpisodeRecord& r, const StepRecord* step) {
    calls.push_back({step ? step->step : -1, r.steps.size(), r.summary.steps});
  };
  result = run_episode(scenario, planner, options);
  return calls;
}

TEST(StepObserver, CalledForTheInitialStateThenOncePerStepInOrder) {
  EpisodeRecord record;
  const std::vector<Call> calls = observe(true, record);
  const int n = record.summary.steps;
  ASSERT_GE(n, 2);
  ASSERT_EQ(calls.size(), static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    EXPECT_EQ(calls[i].step, i - 1) << "call " << i;
    EXPECT_EQ(calls[i].kept, static_cast<std::size_t>(i)) << "call " << i;
    EXPECT_EQ(calls[i].summary_steps, i) << "call " << i;
  }
}

TEST(StepObserver, StillCalledPerStepWithoutKeptSteps) {
  EpisodeRecord record;
  const std::vector<Call> calls = observe(false, record);
  EXPECT_TRUE(record.steps.empty());
  ASSERT_EQ(calls.size(), static_cast<std::size_t>(record.summary.steps) + 1);
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].step, static_cast<int>(i) - 1);
    EXPECT_EQ(calls[i].kept, 0u);
  }
  // Observing changes nothing: the same episode as without an observer.
  const Scenario scenario = paper_scenario();
  GoalSeeker planner;
  RunOptions plain;
  plain.seed = 3;
  plain.max_steps = 12;
  EXPECT_EQ(run_episode(scenario, planner, plain).summary.hash, record.summary.hash);
}

TEST(LiveFrames, DrawnAsTheEpisodeRunsAndEqualToTheReplay) {
  const Scenario scenario = paper_scenario();
  GoalSeeker planner;
  RenderOptions render;
  render.overlays = parse_overlays("all");
  EpisodeFrames live(render, true, true);
  RunOptions options;
  options.seed = 3;
  options.max_steps = 12;
  std::vector<std::pair<std::size_t, int>> drawn;  // (steps recorded, frames drawn) per call
  const StepObserver draw = live.observer();
  options.on_step = [&](const EpisodeRecord& r, const StepRecord* step) {
    draw(r, step);
    drawn.emplace_back(r.steps.size(), live.frames_drawn());
  };
  const EpisodeRecord record = run_episode(scenario, planner, options);
  // Frame k is drawn as soon as step k is recorded, not after the episode.
  ASSERT_EQ(drawn.size(), record.steps.size() + 1);
  for (const auto& [steps, frames] : drawn) EXPECT_EQ(static_cast<std::size_t>(frames), steps);
  live.finish(record);
  EXPECT_EQ(live.frames_drawn(), frame_count(record));
  EXPECT_EQ(live.gif(), episode_gif(record, render));
}

TEST(LiveFrames, NeedTheSteps) {
  const Scenario scenario = paper_scenario();
  GoalSeeker planner;
  EpisodeFrames live(RenderOptions{}, true, false);
  RunOptions options;
  options.max_steps = 3;
  options.keep_steps = false;
  options.on_step = live.observer();
  try {
    run_episode(scenario, planner, options);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("keep_steps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vomcts::render
