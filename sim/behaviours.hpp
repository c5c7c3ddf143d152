#pragma once
// Obstacle behaviours (§2 and more): each decides where its obstacle is at the
// end of every macro-step. They ignore the robot and each other, as in the
// reference. Each draws from its own stream derive_seed(seed, "obstacle", id).
#include <cstdint>
#include <memory>
#include <optional>

#include "core/geometry.hpp"
#include "sim/scenario.hpp"

namespace vomcts {

class ObstacleBehaviour {
 public:
  virtual ~ObstacleBehaviour() = default;
  /// Position at the end of macro-step `step` (which starts at `now`), or
  /// nullopt when the obstacle leaves the world before this step.
  virtual std::optional<Vec2> next(int step, const Vec2& now) = 0;
  /// True once the obstacle is done and must be removed (checked at step ends
  /// and at the start).
  virtual bool finished(const Vec2& /*position*/) const { return false; }
};

/// Builds the behaviour of `obstacle` in a map with `bounds`, macro-step `dt`.
std::unique_ptr<ObstacleBehaviour> make_behaviour(const ObstacleSpec& obstacle,
                                                  const Bounds& bounds, double dt,
                                                  std::uint64_t episode_seed);

}  // namespace vomcts
