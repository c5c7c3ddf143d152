#pragma once
// The goal-directed action samplers of Algorithm 3 (REFERENCE.md §4): the
// MCTS rollout policy without VO, and with VO, which is also VO_PLANNER's
// whole decision rule (with epsilon 0).
#include <algorithm>
#include <cmath>

#include "core/action.hpp"
#include "core/rng.hpp"
#include "planners/vo/velocity_obstacles.hpp"

namespace vomcts {

/// Settings shared by both samplers.
struct SamplerSettings {
  double epsilon = 0.2;     ///< probability of a uniform draw instead of a goal-directed one
  double half_width = 1.0;  ///< rad, delta: goal-directed headings lie within goal direction +- delta
  int attempts = 20;        ///< goal-directed draws tried before falling back (VO only)
};

/// The rollout policy without VO: with probability 1 - epsilon the heading is
/// uniform in goal direction +- delta, clamped to the turning window; else
/// uniform over the window. The speed is uniform in [min_speed, max_speed].
inline Action sample_free_action(const Vec2& position, double heading, const Vec2& goal,
                                 double max_turn, double min_speed, double max_speed,
                                 const SamplerSettings& s, Rng& rng) {
  double turn;
  if (rng.uniform() < s.epsilon) {
    turn = rng.uniform(-max_turn, max_turn);
  } else {
    const double goal_direction = std::atan2(goal.y() - position.y(), goal.x() - position.x());
    const double wanted = goal_direction + rng.uniform(-s.half_width, s.half_width);
    turn = std::clamp(angle_diff(wanted, heading), -max_turn, max_turn);
  }
  const double speed = rng.uniform(min_speed, max_speed);
  return {speed, wrap_angle(heading + turn)};
}

/// The rollout policy with VO. It samples from the forward safe headings at
/// v_max when there are any, else from the backward ones at the backward
/// speed (as the authors' code does), else takes one of vo.escape uniformly
/// (vo_fallback escape) or, when that is empty, stands still: speed 0, a
/// heading uniform on the circle. With probability epsilon: a heading
/// uniform over that set. Otherwise up to `attempts` headings uniform in goal
/// direction +- delta, and the first inside the set is taken; if none is, a
/// safe interval is chosen uniformly and a heading uniformly inside it.
Action sample_vo_action(const VoHeadings& vo, double goal_direction, const SamplerSettings& s,
                        Rng& rng);

}  // namespace vomcts
