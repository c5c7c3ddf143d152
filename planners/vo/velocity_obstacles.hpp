#pragma once
// Velocity obstacles (Algorithm 1, REFERENCE.md §5): the headings within the
// turning window along which one step at a given speed is safe from every
// obstacle and wall, as sorted disjoint AngleIntervals.
//
// Obstacles: each is a disc inflated to r2 = r_i + r_R + v_max,i t_s + margin
// (the robot shrinks to a point, the obstacle may move anywhere within one
// step). With reach L = |v| t_s, a heading is forbidden
//   - `endpoint` (the authors' code): when the one-step end point lies inside
//     the inflated disc, an arc of half-width acos((L^2 + d^2 - r2^2) / (2 L d)).
//     In addition (not in the code) the robot disc's one-step path must not
//     touch the obstacle's body disc as observed (radius r_i + r_R + margin):
//     the end point alone lets a path cut through an obstacle mid-step when
//     v_max,i t_s is small (static obstacles: r2 = r_i + r_R). With the
//     paper's numbers the end-point test implies this one, so it never binds;
//   - `cone` (the paper's text): when the reach disc B(p, L) meets the
//     inflated disc, the whole tangent cone of half-width asin(r2 / d).
// Robot centre inside an inflated disc (d < r2): with `cone`, and with
// `endpoint` when `inside_stops` is set (Algorithm 1, lines 10-11), nothing is
// safe. Otherwise `endpoint` keeps deciding by the end point, as the authors'
// code does (its circle-circle test forbids everything only when the whole
// reach circle lies in the inflated disc, d + L <= r2): the headings that
// lead out of the disc stay safe, so a robot an obstacle has come close to
// can step away instead of waiting to be hit.
//
// Walls are exact segments: a heading is forbidden when the robot disc (radius
// r_R + margin), moved along it for one step, would come closer to the
// segment than its radius. See forbid_wall() in the .cpp for the geometry.
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/params.hpp"
#include "core/planner.hpp"
#include "core/snapshot.hpp"
#include "planners/vo/angle_intervals.hpp"

namespace vomcts {

/// m added to every VO radius built from a snapshot. The simulator's contact
/// test runs in single precision, so discs within float rounding (~1e-6 m at
/// map scale) of touching count as touching; a heading at the very edge of a
/// safe interval must not end there.
inline constexpr double kVoSlack = 1e-5;

enum class VoGeometry {
  endpoint,  ///< the code's: the one-step end point must stay out of the inflated disc
  cone,      ///< the text's: the whole tangent cone to a reachable inflated disc
};

/// "endpoint" / "cone"; throws vomcts::Error for anything else.
VoGeometry vo_geometry_from_string(const std::string& name);
std::string to_string(VoGeometry geometry);

/// What a VO planner does when no heading is safe at v_max nor at the
/// backward speed (docs/planners.md, "When nothing is safe").
enum class VoFallback {
  stop,    ///< Algorithm 1: stand still (speed 0, free to face anywhere)
  escape,  ///< the least-unsafe actions of the ordinary action set (planners/vo/escape.hpp)
};

/// "stop" / "escape"; throws vomcts::Error for anything else.
VoFallback vo_fallback_from_string(const std::string& name);
std::string to_string(VoFallback fallback);

struct VoSettings {
  VoGeometry geometry = VoGeometry::endpoint;
  double safety_margin = 0.0;  ///< m, added to every inflated radius and to the wall clearance
  double obstacle_range = 5.0; ///< m, obstacles farther from the robot (centre to centre) are ignored
  bool inside_stops = false;   ///< endpoint: robot inside an inflated disc -> nothing safe (Algorithm 1)
  VoFallback fallback = VoFallback::stop;  ///< when nothing is safe
};

/// The parameters every VO-using planner declares: vo_geometry, safety_margin,
/// obstacle_range, vo_inside_stops, vo_fallback.
std::vector<ParamSpec> vo_param_specs();
/// Reads them back.
VoSettings vo_settings_from(const Params& params);

/// The world as VO sees it, in flat arrays filled once per planning call.
struct VoWorld {
  std::vector<double> x, y;     ///< m, obstacle centres
  std::vector<double> radius;   ///< m, inflated radius r2 of each obstacle
  std::vector<double> body;     ///< m, r_i + r_R + margin: the disc the path must not touch (endpoint)
  std::vector<Segment> walls;   ///< every wall of the problem
  double wall_clearance = 0.3;  ///< m, r_R + safety margin
  VoGeometry geometry = VoGeometry::endpoint;
  bool inside_stops = false;    ///< see VoSettings::inside_stops (always so for cone)

  /// Fills from the snapshot: obstacles within settings.obstacle_range of the
  /// robot; every radius and the wall clearance include kVoSlack.
  void build(const Snapshot& snapshot, const VoSettings& settings);
  void clear();
  void reserve(std::size_t obstacles, std::size_t wall_count);
  void add_obstacle(const Vec2& centre, double inflated_radius, double body_radius);
};

/// Storage reused by least_unsafe_actions() (planners/vo/escape.hpp).
struct EscapeScratch {
  VoWorld binding;                ///< the obstacles and walls that can decide a margin
  std::vector<Action> candidates;
  std::vector<double> margins;    ///< m, of each candidate
};

/// VO-safe action headings for a robot at `position` that may turn within
/// `window` and then moves with signed `speed` (m/s) for `dt` seconds. For a
/// negative speed the robot moves along heading + pi, so the safe action
/// headings are the safe motion directions turned by pi. Writes the safe set
/// to `out`; returns true when some obstacle or wall constrained it (false
/// means `out` is the whole window). Reuses `builder`'s storage.
bool safe_headings(const VoWorld& world, const Vec2& position, const HeadingWindow& window,
                   double speed, double dt, SafeSetBuilder& builder,
                   std::vector<AngleInterval>& out);

/// The VO picture of one robot state: safe headings for the forward speed
/// v_max and for the backward speed (the action set's lowest, when < 0).
struct VoHeadings {
  std::vector<AngleInterval> forward;   ///< action headings safe at forward_speed
  std::vector<AngleInterval> backward;  ///< action headings safe at backward_speed
  double forward_speed = 0.0;           ///< m/s, v_max
  double backward_speed = 0.0;          ///< m/s, < 0; 0 when the action set has no backward speed
  bool constrained = false;             ///< some constraint cut either set
  /// Nothing safe and the fallback is escape: the least-unsafe moving actions
  /// (escape.hpp). Empty otherwise, and when standing still is least unsafe.
  std::vector<Action> escape;
  double escape_margin = 0.0;  ///< m, the largest one-step margin (escape_score()), when escape ran
  bool any_safe() const { return !forward.empty() || !backward.empty(); }
};

/// Reusable VO evaluator: computes VoHeadings for robot states of one planning call.
class VelocityObstacles {
 public:
  /// Loads the world and the robot's speeds and turn limit from the snapshot.
  void reset(const Snapshot& snapshot, const VoSettings& settings);
  /// Safe headings for a robot at `position` with current `heading`.
  void compute(const Vec2& position, double heading, VoHeadings& out);
  /// The same, except that the backward set is computed only when no forward
  /// heading is safe (else left empty): all that sample_vo_action() needs.
  void compute_forward_first(const Vec2& position, double heading, VoHeadings& out);
  const VoWorld& world() const { return world_; }
  double max_turn() const { return max_turn_; }

 private:
  void compute_sets(const Vec2& position, double heading, bool forward_first, VoHeadings& out);
  VoWorld world_;
  SafeSetBuilder builder_;
  std::size_t max_intervals_ = 1;  ///< bound on the safe intervals of one set
  VoFallback fallback_ = VoFallback::stop;
  std::vector<double> ordinary_offsets_, ordinary_speeds_;  ///< escape's candidates
  EscapeScratch escape_scratch_;
  double dt_ = 1.0;
  double max_turn_ = 1.9;
  double forward_speed_ = 0.3;
  double backward_speed_ = -0.1;
};

/// The VO action set of §5 for a state whose VO picture is `vo`, with the
/// robot at `heading`; `ordinary_offsets` / `ordinary_speeds` describe the
/// ordinary action set (headings relative to the current one). Appends to `out`:
///   - nothing constrains: the ordinary action set;
///   - else forward_speed x `heading_count` headings spread over vo.forward,
///     backward_speed x `heading_count` headings spread over vo.backward;
///   - nothing safe either way: vo.escape when it holds actions (vo_fallback
///     escape), else speed 0 x `heading_count` headings evenly around the
///     full circle.
/// `scratch` holds headings in between.
void append_vo_actions(const VoHeadings& vo, double heading, int heading_count,
                       const std::vector<double>& ordinary_offsets,
                       const std::vector<double>& ordinary_speeds, std::vector<double>& scratch,
                       std::vector<Action>& out);

/// Appends the ordinary action set: speeds x wrap(heading + offsets), speeds outermost
/// (the order of build_action_set()).
void append_ordinary_actions(double heading, const std::vector<double>& offsets,
                             const std::vector<double>& speeds, std::vector<Action>& out);

/// Convenience for tests and tools: the VO action set of the snapshot's robot
/// state (allocates; planners use VelocityObstacles and append_vo_actions).
std::vector<Action> vo_action_set(const Snapshot& snapshot, const VoSettings& settings);

/// The ordinary action set as heading offsets from the current heading and
/// speeds; wrap(heading + offset) x speeds equals build_action_set().
void ordinary_action_offsets(const Snapshot& snapshot, std::vector<double>& offsets,
                             std::vector<double>& speeds);

}  // namespace vomcts
