#pragma once
// The static description of reacting pedestrians (orca, social_force) and of
// recorded ones, as scenario files give them (docs/scenarios.md, "Crowds").
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"

namespace vomcts {

/// s, the default longest time between two crowd updates (crowd.update_period).
/// Measured (docs/simulation.md, "Crowd update period"): one ORCA update per
/// 0.25 s lets a dense circle overlap by up to 0.20 m; at 0.1 s it does not.
inline constexpr double kCrowdUpdatePeriod = 0.1;
/// The most crowd updates one macro-step may be split into.
inline constexpr int kMaxCrowdUpdatesPerStep = 1000;

/// The number of equal updates a macro-step of `dt` (s) is split into so that
/// none is longer than `update_period` (s): ceil(dt / update_period), at least 1.
/// The slack keeps an exact divisor exact: 0.25 s at 0.125 s is 2 updates, not 3.
inline double crowd_updates_per_step(double dt, double update_period) {
  return std::max(1.0, std::ceil(dt / update_period - 1e-9));
}

/// What a reacting pedestrian does once it reaches its goal.
enum class GoalRule {
  fixed,      ///< stays there (keeps avoiding others)
  random,     ///< draws a new random free point of the map (its own seeded stream)
  waypoints,  ///< walks on to the next point of its list, in a loop
};

/// Parameters of an orca or social_force pedestrian.
struct CrowdSpec {
  double preferred_speed = 0.0;      ///< m/s towards the goal; 0: the obstacle's max_speed
  GoalRule goal_rule = GoalRule::fixed;
  std::optional<Vec2> goal;          ///< m; default: where it starts (fixed) or a random point
  std::vector<Vec2> waypoints;       ///< m, for GoalRule::waypoints (after `goal`, if given)
  double goal_radius = 0.3;          ///< m, "arrived" within this centre distance
  bool sees_robot = true;            ///< the robot is one of the bodies it avoids
  double robot_responsibility = 0.5; ///< orca: share of the avoidance ORCA assumes the robot takes
  // orca (van den Berg et al. 2011; RVO2's names)
  double neighbor_distance = 3.0;    ///< m
  int max_neighbors = 10;
  double time_horizon = 2.0;         ///< s
  double time_horizon_obst = 2.0;    ///< s
  double safety_margin = 0.05;       ///< m added to its radius when it avoids (orca)
  // social_force (Helbing & Molnar 1995, parameters of Helbing, Farkas & Vicsek 2000)
  double relaxation_time = 0.5;      ///< s, tau
  double interaction_strength = 2000.0;  ///< N, A
  double interaction_range = 0.08;   ///< m, B
};

/// One recorded pedestrian's annotations, in world metres after the scene's
/// transform, times in seconds of the recording.
struct RecordedTrack {
  int source_id = 0;            ///< the id in the file
  std::vector<double> times;    ///< s, increasing
  std::vector<Vec2> positions;  ///< m
};

/// A recorded pedestrian in an episode: which track, where the episode starts
/// in it, and the rules that hide it.
struct RecordedSpec {
  std::shared_ptr<const std::vector<RecordedTrack>> tracks;
  std::string file;              ///< for the record header
  std::size_t track = 0;         ///< index into *tracks
  double time_offset = 0.0;      ///< s of the recording at episode time 0
  double max_gap = 0.8;          ///< s; a longer gap between annotations hides it
  Bounds crop;                   ///< present only with its centre inside
};

}  // namespace vomcts

namespace vomcts {

/// The standard layouts of reacting pedestrians a scenario can generate.
enum class CrowdLayout {
  circle_crossing,     ///< on a circle, each goal opposite its start (CrowdNav's test)
  square_crossing,     ///< start in one half of a square, goal in the other
  bidirectional_flow,  ///< two halves start at the two ends of a corridor, goals at the other end
};

enum class CrowdModel { orca, social_force };

/// A generated group of reacting pedestrians, placed per seed.
struct CrowdGenerator {
  CrowdLayout layout = CrowdLayout::circle_crossing;
  CrowdModel model = CrowdModel::orca;
  int count = 0;
  double radius = 0.3;        ///< m
  double max_speed = 1.0;     ///< m/s
  CrowdSpec crowd;            ///< goal fields are set per agent by the layout
  Vec2 center = Vec2(5, 5);   ///< m, circle or square centre
  double size = 4.0;          ///< m, circle radius or square side
  Bounds region;              ///< corridor (bidirectional_flow): flows along x
  double end_length = 1.5;    ///< m, depth of the start and goal areas at each corridor end (default: a quarter of its length)
  std::string where;          ///< "file:line:col: obstacles[i]" of its entry, for errors found when placing
};

/// A recording replayed as obstacles; the seed selects the time window.
struct RecordedSource {
  std::string file;
  std::shared_ptr<const std::vector<RecordedTrack>> tracks;
  double annotation_step = 0.4;  ///< s
  double start_time = 0.0;       ///< s of the recording: first window start
  double end_time = 0.0;         ///< s: no window ends past this
  double window_stride = 20.0;   ///< s between the window starts seeds select
  /// m of free gap around the robot's start disc: a window whose start puts
  /// someone closer moves on by whole annotation steps (less than a stride)
  /// until nobody is (or to the clearest start), so no episode begins in a
  /// contact no planner could avoid.
  double start_clearance = 1.0;
  double max_gap = 0.8;          ///< s
  Bounds crop;
  double radius = 0.3;           ///< m
  std::optional<double> max_speed;  ///< m/s told to planners; nullopt: from the data, per pedestrian
};

}  // namespace vomcts
