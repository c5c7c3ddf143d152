#pragma once
// The physical world of one episode: Box2D hosts the walls (static), the robot
// (dynamic circle) and the obstacles (kinematic circles); its contacts decide
// collisions, sub-step by sub-step. Box2D stays behind a pimpl: nothing outside
// sim/ sees it. Authoritative positions are kept in double precision (the
// kinematics are exact), and Box2D bodies follow them each sub-step.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/action.hpp"
#include "core/snapshot.hpp"
#include "sim/record.hpp"
#include "sim/scenario.hpp"

namespace vomcts {

/// What one macro-step produced.
struct WorldStepResult {
  std::vector<ContactEvent> contacts;   ///< every robot contact that began in this step
  StepEvent event = StepEvent::none;    ///< how the step ended, under the scenario's collision mode
  std::optional<ContactEvent> ending;   ///< the contact (or step-end overlap) behind a collision event
  /// Obstacles removed at this step's end (their behaviour finished, e.g. near
  /// their goal), at the step-end position they were removed from.
  std::vector<ObstacleState> removed;
  std::vector<std::string> warnings;
  /// The command the world applied: the planner's, or the nearest one within
  /// the robot's limits (docs/simulation.md, "Limits").
  Action executed;
  /// The planner's command when it was clamped or refused (then `executed`
  /// differs, or nothing moved); empty when it was applied as asked.
  std::optional<Action> requested;
};

class World {
 public:
  World(const Scenario& scenario, std::uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const ProblemSpec& problem() const;
  /// What the planner may see now (obstacle positions lag by the scenario's
  /// sensing_latency). The snapshot points into this world's ProblemSpec.
  Snapshot snapshot() const;
  /// Applies `action` for one macro-step of `substeps` Box2D steps, after the
  /// robot's limits: a command outside them is clamped (a warning), or, with
  /// robot.strict_limits, refused; a non-finite command or one of another
  /// model is always refused. A refused command moves nothing and ends the
  /// step with StepEvent::invalid_action.
  WorldStepResult step(const Action& action);

  int step_index() const;
  RobotPose robot() const;
  std::vector<ObstacleState> obstacles() const;  ///< present ones, by id
  /// The obstacles present now, where they were a fraction `f` in [0, 1] into
  /// the last macro-step (1: obstacles()), on the path the world moved them
  /// along: straight, or a crowd member's pieces (crowd.update_period). For
  /// tests that check gaps between sub-steps; before any step, obstacles().
  std::vector<ObstacleState> obstacles_within_last_step(double f) const;
  const std::vector<ObstacleSpec>& resolved_obstacles() const;
  WorldInfo info() const;
  /// Surface gap from the robot to the nearest obstacle or wall (m, < 0 when overlapping).
  double clearance() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vomcts
