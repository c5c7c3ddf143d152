// The arc-aware VO of motion primitives (planners/vo/primitive_vo.hpp)
// against a brute-force oracle: every primitive the cone geometry keeps is
// clear of every obstacle (wherever it walks at its max speed) and every wall
// at each of 400 instants of its arc.
#include "planners/vo/primitive_vo.hpp"

#include <gtest/gtest.h>

#include "core/kinematics.hpp"
#include "snapshot_util.hpp"

namespace vomcts {
namespace {

/// Surface gap along the arc, the worst instant: obstacle j may be anywhere
/// within v_max,j t of where it was seen; walls stand still.
double oracle_gap(const Snapshot& s, const BodyRate& rate, double dt) {
  double worst = std::numeric_limits<double>::infinity();
  constexpr int kSamples = 400;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = dt * i / kSamples;
    Vec2 q = s.robot.position;
    double h = s.robot.heading;
    advance_on_arc(q, h, rate, t);
    for (const ObstacleView& o : s.obstacles)
      worst = std::min(worst, (q - o.position).norm() - s.robot.radius - o.radius - o.max_speed * t);
    for (const Segment& w : s.spec().walls)
      worst = std::min(worst, distance_to_segment(w, q) - s.robot.radius);
  }
  return worst;
}

void check_against_oracle(Kinematics model) {
  const auto problem = test::rate_model_problem(model);
  VoSettings settings;
  settings.geometry = VoGeometry::cone;
  Rng rng(derive_seed(13, to_string(model)));
  PrimitiveVo vo;
  std::vector<Action> primitives, safe;
  int kept = 0, refused = 0, unsafe_refused = 0;
  for (int scene = 0; scene < 300; ++scene) {
    Snapshot s = test::random_snapshot_with_close_obstacles(*problem, rng);
    test::set_rate_model_robot(s, model);
    s.robot.speed = rng.uniform(0.0, 0.3);
    s.robot.turn_rate = rng.uniform(-1.5, 1.5);
    for (ObstacleView& o : s.obstacles) o.max_speed = rng.uniform(0.0, 0.3);
    VoWorld world;
    world.build(s, settings);
    build_primitives(s.robot, problem->robot_limits, problem->dt, 5, 11, 7, primitives);
    safe.clear();
    vo.filter(world, s.robot.position, s.robot.heading, problem->robot_limits, problem->dt, primitives, safe);
    for (const Action& a : primitives) {
      const BodyRate rate = body_rate(a, problem->robot_limits);
      const bool judged_safe = contains_action(safe, a);
      EXPECT_EQ(judged_safe, vo.arc_safe(world, s.robot.position, s.robot.heading, rate, problem->dt));
      const double gap = oracle_gap(s, rate, problem->dt);
      if (judged_safe) {
        ++kept;
        EXPECT_GE(gap, 0.0) << "scene " << scene << ": (" << rate.v << ", " << rate.omega << ")";
      } else {
        ++refused;
        unsafe_refused += gap < 0.0;
      }
    }
  }
  // Neither vacuous nor blind: it keeps many and refuses some truly unsafe ones.
  EXPECT_GT(kept, 5000);
  EXPECT_GT(unsafe_refused, 500);
  std::printf("[ counts   ] %s: %d kept, %d refused (%d of them unsafe by the oracle)\n",
              to_string(model), kept, refused, unsafe_refused);
}

TEST(PrimitiveVo, ConeArcsKeptAreSafeAtEveryInstantUnicycle) { check_against_oracle(Kinematics::unicycle); }
TEST(PrimitiveVo, ConeArcsKeptAreSafeAtEveryInstantDiffDrive) { check_against_oracle(Kinematics::diff_drive); }

TEST(PrimitiveVo, AnArcIsJudgedOnItsChordsNotItsEndHeading) {
  // An obstacle dead ahead: driving straight into it is unsafe; a hard left
  // arc whose chords all point left of the obstacle's cone is safe.
  auto problem = test::paper_problem();
  Snapshot s = test::snapshot_at(*problem, {5, 5}, 0.0);
  test::add_obstacle(s, {5.7, 5.0}, 0.2, 0.0);  // 0.7 m: within reach 0.3 + r2 0.5
  VoSettings settings;
  settings.geometry = VoGeometry::cone;
  VoWorld world;
  world.build(s, settings);
  PrimitiveVo vo;
  EXPECT_FALSE(vo.arc_safe(world, s.robot.position, 0.0, {0.3, 0.0}, 1.0));
  EXPECT_TRUE(vo.arc_safe(world, s.robot.position, kPi / 2, {0.3, 1.0}, 1.0));
  // Starting towards the obstacle and turning away: the first chords still
  // point into its cone.
  EXPECT_FALSE(vo.arc_safe(world, s.robot.position, 0.0, {0.3, 1.9}, 1.0));
  EXPECT_TRUE(set_contains_interval({{-0.5, 0.5}}, -0.2, 0.3));
  EXPECT_FALSE(set_contains_interval({{-0.5, 0.5}}, -0.2, 0.6));
  EXPECT_TRUE(set_contains_interval({{3.0, 3.5}}, -3.2, -2.9));  // across +-pi
}

}  // namespace
}  // namespace vomcts
