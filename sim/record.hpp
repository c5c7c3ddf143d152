#pragma once
// The episode record: what happened, step by step, written as one JSON file
// per episode (docs/record.md documents every field and the episode hash).
// The renderer, metrics and sweeps read only this; none of them sees Box2D.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/action.hpp"
#include "core/hash.hpp"
#include "core/planner.hpp"
#include "core/snapshot.hpp"
#include "sim/metrics.hpp"

namespace vomcts {

/// The kind of body the robot touched.
enum class BodyKind { obstacle, wall };

/// One robot contact reported by Box2D during a sub-step.
struct ContactEvent {
  int step = 0;              ///< macro-step in which it began
  int substep = 0;           ///< 1..substeps: the sub-step at whose end it was first touching
  double time = 0.0;         ///< s since the episode start
  BodyKind kind = BodyKind::obstacle;
  int body_id = 0;           ///< obstacle id, or wall index (borders are 0..3)
  bool border_wall = false;  ///< a map border (the outcome is then out_of_bounds)
  Vec2 point = Vec2::Zero();   ///< m, world contact point
  Vec2 normal = Vec2::Zero();  ///< unit, from the robot towards the other body
  double closing_speed = 0.0;  ///< m/s along the normal (> 0: the gap was closing)
  double robot_share = 0.0;    ///< share of closing_speed due to the robot, in [0, 1] when closing
  double obstacle_share = 0.0; ///< share due to the obstacle (0 for walls)
  bool robot_moving = false;   ///< the reference's flag: the action's speed was not 0
  bool missed_by_step_end = false;  ///< the reference's step-end check would not see it
};

/// The robot was at fault (the record's "fault" field, the collision_at_fault
/// metric and `expect: collision.fault`): always for a wall; for an obstacle,
/// when the robot was closing the gap (robot_share > 0) at least as fast as the
/// obstacle. A contact nobody closed (both shares 0: a recorded pedestrian that
/// appears on a standing robot, bodies already touching at the start) is not
/// the robot's: the tie is broken towards the robot only between two movers.
inline bool robot_at_fault(const ContactEvent& c) {
  if (c.kind == BodyKind::wall) return true;
  return c.robot_share > 0.0 && c.robot_share >= c.obstacle_share;
}

/// An obstacle's state at one instant.
struct ObstacleState {
  int id = 0;
  Vec2 position = Vec2::Zero();  ///< m
  double radius = 0.2;           ///< m
  double max_speed = 0.2;        ///< m/s
  /// m/s, the true velocity over the step that ended at this state (the world
  /// knows it; planners never see it). Absent in the initial state and in
  /// records written before it was kept.
  std::optional<Vec2> velocity;
};

/// Robot pose at one instant.
struct RobotPose {
  Vec2 position = Vec2::Zero();  ///< m
  double heading = 0.0;          ///< rad
  double speed = 0.0;            ///< m/s (of the action just applied)
};

/// One macro-step: the decision taken at `time` and the state it led to.
struct StepRecord {
  int step = 0;                  ///< 0-based
  double time = 0.0;             ///< s, at the start of the step
  Action action;                 ///< the command the world executed
  std::optional<Action> requested;  ///< the planner's command, when the world clamped or refused it
  double reward = 0.0;
  RobotPose robot;               ///< after the step
  std::vector<ObstacleState> obstacles;  ///< after the step (present ones)
  /// Removed at this step's end (their behaviour finished, e.g. near their
  /// goal), at the step-end position they moved to before removal.
  std::vector<ObstacleState> removed;
  std::vector<ContactEvent> contacts;    ///< began during this step
  double planning_time = 0.0;    ///< s, steady clock, planner call only
  PlanStats stats;               ///< the planner's report for this decision
  std::vector<std::string> warnings;  ///< e.g. a non-finite action replaced by stop
};

/// Static facts of the episode the renderer and analyses need.
struct WorldInfo {
  Bounds map;
  std::vector<Segment> walls;  ///< borders first
  int border_wall_count = 4;
  Vec2 goal = Vec2::Zero();
  double goal_tolerance = 0.3;
  double robot_radius = 0.3;
  double dt = 1.0;
  int substeps = 20;
};

/// invalid_action: the world refused a command (non-finite, another model's,
/// or outside the limits under robot.strict_limits).
enum class Outcome { success, collision, out_of_bounds, timeout, invalid_action };
const char* to_string(Outcome o);
std::optional<Outcome> outcome_from_string(const std::string& s);

struct EpisodeSummary {
  Outcome outcome = Outcome::timeout;
  int steps = 0;
  double discounted_return = 0.0;
  double undiscounted_return = 0.0;
  std::optional<ContactEvent> collision;  ///< the contact (or step-end overlap) that ended it
  bool collided_while_moving = false;    ///< ended in a collision while the action's speed was not 0 (the paper's collision rate)
  bool any_collision = false;            ///< ended in a collision with an obstacle or interior wall, moving or not
  int contacts = 0;                      ///< contacts over the episode
  int contacts_missed_by_step_end = 0;
  double path_length = 0.0;              ///< m
  double min_clearance = 0.0;            ///< m, surface gap to the nearest obstacle or wall, at step ends
  double mean_planning_time = 0.0;       ///< s
  double max_planning_time = 0.0;        ///< s
  int warnings = 0;
  int clamped_commands = 0;              ///< steps whose command the world clamped to the limits
  std::uint64_t hash = 0;                ///< episode hash (docs/record.md)
  EpisodeMetrics metrics;                ///< docs/metrics.md
};

struct EpisodeRecord {
  // header
  std::string version;
  std::string scenario_file;
  nlohmann::json scenario;    ///< the resolved scenario (obstacles placed for this seed)
  std::uint64_t seed = 0;
  std::string planner;
  std::map<std::string, std::string> planner_params;
  WorldInfo world;
  RobotPose initial_robot;
  std::vector<ObstacleState> initial_obstacles;
  // body
  std::vector<StepRecord> steps;
  /// Whether steps carry `removed`: false for a record read from a version
  /// that did not write it (then a removed obstacle's last move is unknown).
  bool removals_known = true;
  EpisodeSummary summary;
};

/// The episode hash over the initial state and every step's robot and
/// obstacle positions, as documented in docs/record.md.
std::uint64_t episode_hash(const EpisodeRecord& record);

/// Adds one state's words to a running episode hash (step -1 is the initial
/// state): the episode loop hashes as it goes, with or without kept steps,
/// and episode_hash() re-reads a record through the same words.
void hash_episode_state(Fnv1a64& h, std::int64_t step, const RobotPose& robot,
                        const std::vector<ObstacleState>& obstacles);

/// Hash as 16 lower-case hex digits.
std::string hash_hex(std::uint64_t h);

nlohmann::json to_json(const EpisodeRecord& record);
/// Parts of to_json(), for the Python binding's per-step info and summaries.
nlohmann::json summary_to_json(const EpisodeSummary& summary);
nlohmann::json contact_to_json(const ContactEvent& contact);
nlohmann::json stats_to_json(const PlanStats& stats);
/// The two numbers of a command, as records write them: heading_jump
/// (speed, heading), unicycle (v, omega), diff_drive (left, right).
std::pair<double, double> command_numbers(const Action& action);
/// The command of `model` from its two numbers (the inverse).
Action command_of(Kinematics model, double first, double second);
/// Throws vomcts::Error naming the field when the JSON is not a record.
EpisodeRecord record_from_json(const nlohmann::json& j);
/// Writes the record atomically (temporary file, then rename).
void write_record(const EpisodeRecord& record, const std::string& path);
/// The JSON text write_record writes (for staging it with other outputs).
std::string record_text(const EpisodeRecord& record);
EpisodeRecord read_record(const std::string& path);

/// Checks that a record read from a file is one the episode loop could have
/// written: steps numbered 0, 1, ... in order, obstacle ids unique in every
/// state, and (when the steps are kept) summary.hash equal to episode_hash().
/// Throws vomcts::Error naming the first step or id that is wrong and both
/// hashes. `vomcts replay` runs it unless --no-verify.
void verify_record(const EpisodeRecord& record);

}  // namespace vomcts
