#pragma once
// A scenario: the static model of an episode, loaded from YAML (docs/scenarios.md
// documents every field). Obstacles come as explicit entries, generated groups
// and playback files; generated ones are placed per seed by resolve_obstacles().
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/action.hpp"
#include "core/geometry.hpp"
#include "core/kinematics.hpp"
#include "core/reward.hpp"
#include "sim/crowd/crowd_spec.hpp"
#include "sim/metrics.hpp"

namespace YAML {
class Node;
}

namespace vomcts {

/// Which check ends an episode on a collision.
enum class CollisionMode {
  contact,   ///< a Box2D contact in any sub-step (the default)
  step_end,  ///< the reference's centre-distance check at step ends only
};

/// The kinds of obstacle behaviour (docs/scenarios.md, §2).
enum class BehaviourType {
  intention, intention_text, static_, linear, trefoil, waypoints, playback,
  orca, social_force,  ///< reacting pedestrians (sim/crowd)
  recorded,            ///< a recorded pedestrian (ETH/UCY obsmat, trajnet++)
};

const char* to_string(BehaviourType t);

/// Parsed trajectories of a playback CSV (step,id,x,y[,removed]), shared by its obstacles.
struct PlaybackData {
  std::string path;
  /// positions[id][step] for the obstacles listed at step 0, up to the step
  /// before the first one they are missing from; past the end means removed.
  std::map<int, std::vector<Vec2>> positions;
  /// Ids whose last row is marked removed: the obstacle moves there during
  /// that step and is removed at its end (as one that reached its goal is),
  /// rather than vanishing at the step's start.
  std::set<int> removed_after_last_row;
  int steps = 0;  ///< number of steps in the file
};

/// rad; intention_text's heading noise (the paper's text, §3) when the
/// scenario gives none; intention's (the code's) is BehaviourSpec's.
inline constexpr double kIntentionTextHeadingNoise = 0.05;

/// Parameters of a behaviour; fields not used by its type are ignored.
struct BehaviourSpec {
  BehaviourType type = BehaviourType::static_;
  // intention (code, §2)
  double full_speed_probability = 0.5;  ///< P(speed = max_speed)
  double speed_noise = 0.15;            ///< else speed ~ U(-speed_noise, speed_noise), m/s
  double heading_noise = 1.25;          ///< rad, heading = goal direction + U(-h, h)
  double remove_radius = 1.0;           ///< m; removed once this close to its goal (0: never)
  std::optional<Vec2> goal;             ///< fixed goal; default: a random map corner (code) or point (text)
  // linear
  Vec2 velocity = Vec2::Zero();         ///< m/s
  // trefoil
  double direction = 1.0;               ///< +1 or -1, the +- of §2
  double phase = 0.0;                   ///< s, added to t
  double scale = 1.0;                   ///< multiplies the trefoil displacement
  // waypoints
  std::vector<Vec2> waypoints;          ///< m, visited in a loop
  double speed = 0.2;                   ///< m/s
  // playback
  std::shared_ptr<const PlaybackData> playback;
  int playback_id = 0;
  // orca, social_force
  CrowdSpec crowd;
  // recorded
  RecordedSpec recorded;
};

/// One obstacle, resolved: where it starts and how it moves.
struct ObstacleSpec {
  int id = 0;
  Vec2 position = Vec2::Zero();  ///< m, at step 0
  double radius = 0.2;           ///< m
  double max_speed = 0.2;        ///< m/s, what planners are told (and what the world checks)
  BehaviourSpec behaviour;
};

/// How a generated group places its obstacles.
enum class PlacementRule {
  grid,     ///< the code's: (floor(W U), floor(H U)) integer grid points
  uniform,  ///< uniform in the map, disc inside the map
};

struct ObstacleGroup {
  int count = 0;
  PlacementRule placement = PlacementRule::grid;
  double min_start_distance = 2.0;  ///< m, resampled while nearer to the robot start
  double min_goal_distance = 0.0;   ///< m, resampled while nearer to the goal
  double radius = 0.2;              ///< m
  double max_speed = 0.2;           ///< m/s
  BehaviourSpec behaviour;
};

struct RobotSpec {
  Vec2 start = Vec2(1.0, 1.0);   ///< m
  double heading = 0.39269908169872414;  ///< rad (pi/8)
  Vec2 goal = Vec2(9.0, 9.0);    ///< m
  double radius = 0.3;           ///< m
  double max_speed = 0.3;        ///< m/s
  double min_speed = -0.1;       ///< m/s (<= 0)
  double max_turn_rate = 1.9;    ///< rad/s (diff_drive: derived, 2 max_wheel_speed / wheel_base)
  RobotLimits limits;            ///< the kinematic model (robot.kinematics) and its other limits
  bool strict_limits = false;    ///< a command outside the limits ends the episode (invalid_action)
};

struct EpisodeSpec {
  double dt = 1.0;                 ///< s, t_s
  int substeps = 20;               ///< Box2D steps per macro-step
  int max_steps = 1000;
  CollisionMode collision = CollisionMode::contact;
  std::uint64_t seed = 1;          ///< default seed when none is given
  int sensing_latency = 0;         ///< steps of lag in the obstacle positions planners see
  ActionSpaceSpec action_space;
};

struct PlannerDefaults {
  std::string name;                           ///< empty: none given
  std::map<std::string, std::string> params;  ///< name -> value text
  /// "file:line:col: planner.name" and, per parameter, "...: planner.params.k":
  /// where a planner error points (the registry is checked by the tools).
  std::string name_at;
  std::map<std::string, std::string> params_at;
};

struct Scenario {
  std::string path;         ///< the file it came from ("" when built in code)
  std::string name;
  std::string description;
  Bounds map;
  std::vector<Segment> interior_walls;  ///< the 4 borders are implicit
  RobotSpec robot;
  std::vector<ObstacleSpec> obstacles;  ///< explicit entries and playback files (ids assigned)
  std::vector<ObstacleGroup> groups;    ///< generated per seed, ids after the explicit ones
  std::vector<CrowdGenerator> generators;  ///< reacting pedestrians placed per seed, ids after the groups'
  std::vector<RecordedSource> recorded;    ///< recorded pedestrians (window per seed), ids last
  EpisodeSpec episode;
  /// s (crowd.update_period): the longest time between two updates of the
  /// reacting pedestrians; each macro-step is split into the fewest equal updates
  /// that keep to it (one when it is at least dt).
  double crowd_update_period = kCrowdUpdatePeriod;
  RewardSpec reward;
  PlannerDefaults planner;
  MetricSettings metrics;               ///< `metrics:` thresholds (docs/metrics.md); change no trajectory
  nlohmann::json expect;                ///< the raw `expect:` block, for `vomcts test` (null if none)

  /// The 4 border walls (bottom, right, top, left) followed by the interior ones.
  std::vector<Segment> all_walls() const;
};

/// Loads and validates a scenario file. Throws vomcts::Error as
/// "file:line:col: field: what is wrong".
Scenario load_scenario(const std::string& path);
/// Same, from YAML text; `name_for_errors` stands in for the file name and
/// relative playback paths resolve against `base_dir`.
Scenario parse_scenario(const std::string& yaml_text, const std::string& name_for_errors,
                        const std::string& base_dir = ".");
/// Same, from a parsed YAML document (sweeps merge overrides into one).
Scenario parse_scenario_node(const YAML::Node& root, const std::string& name_for_errors,
                             const std::string& base_dir = ".");

/// Every obstacle of the scenario for this seed, in ascending id: explicit
/// ones and the groups placed with the stream derive_seed(seed, "placement").
std::vector<ObstacleSpec> resolve_obstacles(const Scenario& scenario, std::uint64_t seed);

/// Reads a playback CSV (step,id,x,y[,removed]; '#' comment lines and a header allowed).
std::shared_ptr<const PlaybackData> load_playback(const std::string& path);

/// Relative (and absolute, m/s) slack of the load-time speed check: an
/// obstacle whose known speed exceeds its declared max_speed by more is an
/// error (docs/scenarios.md, "max_speed"). Loaders of new moving obstacles
/// (recorded pedestrians) use exceeds_declared_speed() too.
inline constexpr double kSpeedCheckTolerance = 1e-9;
bool exceeds_declared_speed(double known_speed, double declared_max_speed);
/// Same, from CSV text; `name_for_errors` stands in for the file name.
std::shared_ptr<const PlaybackData> parse_playback(const std::string& csv_text,
                                                   const std::string& name_for_errors);

/// The resolved scenario as JSON, for record headers.
nlohmann::json scenario_to_json(const Scenario& scenario, const std::vector<ObstacleSpec>& resolved);

}  // namespace vomcts
