#include "planners/mcts_vo_plus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "planners/mcts/mcts.hpp"
#include "planners/mcts/model.hpp"
#include "planners/vo/escape.hpp"
#include "planners/stat_keys.hpp"

namespace vomcts {

NoSafeRule no_safe_rule_from_string(const std::string& name) {
  if (name == "stop") return NoSafeRule::stop;
  if (name == "time_to_reach") return NoSafeRule::time_to_reach;
  if (name == "search") return NoSafeRule::search;
  throw Error(
      detail::concat("no_safe_rule: '", name, "' is not one of stop | time_to_reach | search"));
}

TwoStep two_step_from_string(const std::string& name) {
  if (name == "off") return TwoStep::off;
  if (name == "worst_case") return TwoStep::worst_case;
  if (name == "predicted") return TwoStep::predicted;
  throw Error(detail::concat("two_step: '", name, "' is not one of off | worst_case | predicted"));
}

// ---------------------------------------------------------------------------
// Idea 1: velocities from the positions of earlier snapshots.

void VelocityTracker::observe(const Snapshot& snapshot, int window) {
  if (window <= 0) {
    tracks_.clear();
    return;
  }
  for (const ObstacleView& o : snapshot.obstacles) {
    std::vector<Sample>& t = tracks_[o.id];
    if (!t.empty() && t.back().step >= snapshot.step) t.clear();
    t.push_back({snapshot.step, o.position});
    // Keep the samples of the last `window` steps (the oldest is the baseline).
    const int oldest = snapshot.step - window;
    std::size_t drop = 0;
    while (drop + 1 < t.size() && t[drop].step < oldest) ++drop;
    t.erase(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(drop));
  }
  // Obstacles gone for longer than the window are forgotten.
  for (auto it = tracks_.begin(); it != tracks_.end();)
    it = it->second.back().step < snapshot.step - window ? tracks_.erase(it) : std::next(it);
}

VelocityTracker::Estimate VelocityTracker::estimate(int id, double dt, double max_speed) const {
  const auto it = tracks_.find(id);
  if (it == tracks_.end() || it->second.size() < 2) return {};
  const Sample& a = it->second.front();
  const Sample& b = it->second.back();
  Vec2 v = (b.position - a.position) / ((b.step - a.step) * dt);
  const double speed = v.norm();
  if (speed > max_speed) v *= max_speed / speed;  // the snapshot's bound is known to hold
  Estimate e{v, true};
  // The spread: RMS deviation of the per-interval velocities from the estimate.
  const std::vector<Sample>& t = it->second;
  if (t.size() >= 3) {
    double sum2 = 0.0;
    for (std::size_t k = 1; k < t.size(); ++k) {
      const Vec2 vk = (t[k].position - t[k - 1].position) / ((t[k].step - t[k - 1].step) * dt);
      sum2 += (vk - v).squaredNorm();
    }
    e.spread = std::min(max_speed, std::sqrt(sum2 / static_cast<double>(t.size() - 1)));
    e.spread_known = true;
  }
  return e;
}

// ---------------------------------------------------------------------------
// Idea 2: the predicted world, by level j = min(k, H) of the simulated step k.

namespace {

/// The search's model: the robot as in §3 (heading_jump), obstacles moving
/// along their estimates with growing discs, walls fixed. Flat arrays per
/// level so that a simulated step is one branch-free loop.
class PredictedModel {
 public:
  /// Level j's obstacle i: centre x_[j n + i], collision radius^2 hit2_, threat radius^2 near2_.
  void build(const Snapshot& snapshot, const PlusSettings& s, const VelocityTracker& tracker,
             std::vector<const ObstacleView*>& kept) {
    const ProblemSpec& spec = snapshot.spec();
    const RobotState& robot = snapshot.robot;
    levels_ = std::max(1, s.horizon);
    n_ = kept.size();
    x_.assign((levels_ + 1) * n_, 0.0);
    y_.assign((levels_ + 1) * n_, 0.0);
    hit2_.assign((levels_ + 1) * n_, 0.0);
    near2_.assign((levels_ + 1) * n_, 0.0);
    vx_.assign(n_, 0.0);
    vy_.assign(n_, 0.0);
    spread_.assign(n_, 0.0);
    body_.assign(n_, 0.0);
    max_speed_.assign(n_, 0.0);
    predicted_reach_ = s.predicted_reach;
    reach_spread_ = s.reach_spread;
    for (std::size_t i = 0; i < n_; ++i) {
      const ObstacleView& o = *kept[i];
      const VelocityTracker::Estimate e =
          s.velocity_window > 0 ? tracker.estimate(o.id, spec.dt, o.max_speed)
                                : VelocityTracker::Estimate{};
      body_[i] = o.radius + robot.radius + s.vo.safety_margin + kVoSlack;
      max_speed_[i] = o.max_speed;
      vx_[i] = e.velocity.x();
      vy_[i] = e.velocity.y();
      // Without an estimate (first sighting) the spread is the worst case,
      // except when estimation is switched off altogether (the static model).
      spread_[i] = (e.known || s.velocity_window == 0) ? std::min(s.uncertainty_speed, o.max_speed)
                                                        : o.max_speed;
      if (s.measured_spread && e.spread_known) spread_[i] = e.spread;
      for (int j = 0; j <= levels_; ++j) {
        const double t = j * spec.dt;
        const std::size_t at = j * n_ + i;
        x_[at] = std::clamp(o.position.x() + vx_[i] * t, spec.map.min.x(), spec.map.max.x());
        y_[at] = std::clamp(o.position.y() + vy_[i] * t, spec.map.min.y(), spec.map.max.y());
        const double hit = robot.radius + o.radius + spread_[i] * t;
        hit2_[at] = hit * hit;
        const double near = hit + o.max_speed * s.evade_time;
        near2_[at] = s.evade_time > 0.0 ? near * near : 0.0;
      }
    }
    map_ = spec.map;
    goal_ = spec.goal;
    reward_ = spec.reward;
    dt_ = spec.dt;
    robot_radius_ = robot.radius;
    goal_tolerance2_ = spec.reward.goal_tolerance * spec.reward.goal_tolerance;
    distance_scale_ = spec.distance_scale();
    threat_weight_ = s.evade_time > 0.0 ? s.threat_weight : 0.0;
    interior_walls_.clear();
    for (const Segment& w : spec.walls)
      if (!on_map_border(w, map_)) interior_walls_.push_back(w);
  }

  /// One simulated step k (1 = the first from the snapshot), §1's reward in
  /// its order (goal, collision, out of bounds), minus the threat charge.
  StepOutcome step(Vec2& position, double& heading, const Action& action, int k) const {
    heading = action.heading;
    const double d = action.speed * dt_;
    position.x() += d * std::cos(action.heading);
    position.y() += d * std::sin(action.heading);
    const double gx = position.x() - goal_.x();
    const double gy = position.y() - goal_.y();
    const double goal_d2 = gx * gx + gy * gy;
    if (goal_d2 <= goal_tolerance2_) return {reward_.goal_reward, true};
    const std::size_t base = static_cast<std::size_t>(std::min(k, levels_)) * n_;
    const double px = position.x(), py = position.y();
    bool hit = false, near = false;
    for (std::size_t i = 0; i < n_; ++i) {
      const double dx = x_[base + i] - px;
      const double dy = y_[base + i] - py;
      const double d2 = dx * dx + dy * dy;
      hit |= d2 <= hit2_[base + i];
      near |= d2 < near2_[base + i];
    }
    if (hit) return {reward_.collision_reward, true};
    for (const Segment& w : interior_walls_)
      if (distance_to_segment(w, position) <= robot_radius_) return {reward_.collision_reward, true};
    if (!map_.contains_disc(position, robot_radius_)) return {reward_.out_of_bounds_reward, true};
    return {-std::sqrt(goal_d2) / distance_scale_ - (near ? threat_weight_ : 0.0), false};
  }

  /// The VO world a tree node at depth `depth` >= 1 steps in: the predicted
  /// discs at the end of its step, each inflated as r_R + r_i + s_i t (no
  /// v_max term: the spread stands for the uncertainty), walls as Algorithm 1.
  void vo_world(int depth, const VoWorld& observed, VoWorld& out) const {
    const int j = std::min(depth + 1, levels_);
    out.clear();
    for (std::size_t i = 0; i < n_; ++i) {
      const std::size_t at = j * n_ + i;
      const double body = observed.body[i];
      out.add_obstacle({x_[at], y_[at]}, body + spread_[i] * j * dt_, body);
    }
    out.walls = observed.walls;
    out.wall_clearance = observed.wall_clearance;
    out.geometry = VoGeometry::endpoint;
    out.inside_stops = false;
  }
  /// s from now until obstacle i could first touch a robot that is at `q`
  /// now and moves at the constant velocity `u` (0: standing): worst case,
  /// the body disc grown by v_max,i per second closing at v_max,i + |u|;
  /// predicted, the disc moving along the estimate v_i and grown by its
  /// spread s_i, the smallest t >= 0 with |q + u t - p_i - v_i t| <= b_i + s_i t
  /// (infinite when it never does). Bodies as Algorithm 1's (r_R + r_i +
  /// margin + slack).
  double time_to_reach(std::size_t i, const Vec2& q, const Vec2& u = Vec2::Zero()) const {
    const double b = body_[i];
    const double wx = q.x() - x_[i], wy = q.y() - y_[i];
    const double w2 = wx * wx + wy * wy;
    if (w2 <= b * b) return 0.0;
    const double w = std::sqrt(w2);
    if (!predicted_reach_) {
      const double closing = max_speed_[i] + u.norm();
      return closing > 0.0 ? (w - b) / closing : kNever;
    }
    // With r = v_i - u the obstacle's velocity relative to the robot:
    // (r.r - s^2) t^2 - 2 (w.r + b s) t + (w.w - b^2) = 0, its least root >= 0.
    const double s = std::max(spread_[i], std::min(reach_spread_, max_speed_[i]));
    const double rx = vx_[i] - u.x(), ry = vy_[i] - u.y();
    const double qa = rx * rx + ry * ry - s * s;
    const double qb = -2.0 * (wx * rx + wy * ry + b * s);
    const double qc = w2 - b * b;  // > 0
    if (std::abs(qa) < 1e-12) return qb < 0.0 ? -qc / qb : kNever;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (disc < 0.0) return kNever;  // (qa > 0 here: qa < 0 gives disc > 0)
    const double root = std::sqrt(disc);
    const double t1 = (-qb - root) / (2.0 * qa), t2 = (-qb + root) / (2.0 * qa);
    const double lo = std::min(t1, t2), hi = std::max(t1, t2);
    if (lo >= 0.0) return lo;
    return hi >= 0.0 ? hi : kNever;
  }
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  Vec2 centre(int level, std::size_t i) const {
    const std::size_t at = static_cast<std::size_t>(std::min(level, levels_)) * n_ + i;
    return {x_[at], y_[at]};
  }
  double spread(std::size_t i) const { return spread_[i]; }
  int levels() const { return levels_; }
  std::size_t obstacle_count() const { return n_; }

 private:
  std::size_t n_ = 0;
  int levels_ = 1;
  std::vector<double> x_, y_, hit2_, near2_, vx_, vy_, spread_;
  std::vector<double> body_, max_speed_;  ///< m, Algorithm 1's body radius; m/s
  bool predicted_reach_ = false;
  double reach_spread_ = 0.0;  ///< m/s, least spread of the time-to-reach discs
  std::vector<Segment> interior_walls_;
  Bounds map_;
  Vec2 goal_ = Vec2::Zero();
  RewardSpec reward_;
  double dt_ = 1.0, robot_radius_ = 0.3, goal_tolerance2_ = 0.09, distance_scale_ = 1.0;
  double threat_weight_ = 0.0;
};

struct Node {
  Vec2 position = Vec2::Zero();
  double heading = 0.0;
  int first_edge = 0;
  int edge_count = 0;
  int untried = 0;
  int visits = 0;
  int depth = 0;
};

struct Edge {
  Action action;
  double q = 0.0;
  double reward = 0.0;
  int visits = 0;
  int child = -1;
  bool terminal = false;
};

}  // namespace

// ---------------------------------------------------------------------------

struct MctsVoPlusPlanner::Search {
  PlusSettings s;
  VelocityTracker tracker;
  PredictedModel model;
  VoWorld observed;                  ///< Algorithm 1's world (the root's), obstacles in `kept` order
  std::vector<VoWorld> level_worlds; ///< predicted VO worlds by tree depth (1..levels)
  std::vector<const ObstacleView*> kept;
  SafeSetBuilder builder;
  VoHeadings root_vo, node_vo;
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::vector<int> path;  ///< edge indices
  std::vector<int> path_nodes;
  std::vector<Action> actions;
  std::vector<double> heading_scratch, offsets, speeds;
  int heading_count = 11;
  double max_turn = 1.9, dt = 1.0, backward_speed = 0.0, forward_speed = 0.3;
  Vec2 goal = Vec2::Zero();
  int deepest = 0;
  bool root_nothing_safe = false;
  int predicted_traps = 0;

  void vo_sets(const VoWorld& world, const Vec2& p, double heading, VoHeadings& out) {
    const HeadingWindow window{heading, max_turn};
    out.forward_speed = forward_speed;
    out.backward_speed = backward_speed;
    bool constrained = safe_headings(world, p, window, forward_speed, dt, builder, out.forward);
    if (backward_speed < 0.0)
      constrained = safe_headings(world, p, window, backward_speed, dt, builder, out.backward) ||
                    constrained;
    else
      out.backward.clear();
    out.constrained = constrained;
    out.escape.clear();
    out.escape_margin = 0.0;
  }

  /// Idea 3: the candidates (standing still first, then the ordinary action
  /// set) whose one-step path touches nothing as observed, scored by the
  /// time at which an obstacle could first touch the robot at the end point
  /// (time_to_reach()); the latest wins (standing still on ties).
  void time_to_reach_actions(const Vec2& p, double heading, std::vector<Action>& out) {
    out.clear();
    const auto score = [&](const Action& a, bool& usable) {
      usable = a.speed == 0.0 || escape_score(observed, p, a, dt).clearance > 0.0;
      const Vec2 u = a.speed * unit(a.heading);
      const Vec2 end = p + dt * u;
      double t = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < observed.x.size(); ++i) {
        t = std::min(t, model.time_to_reach(i, end));
        // The way there as well as the end point: an obstacle crossing the
        // path within the step (reach_path) reaches the robot at that time.
        if (s.reach_path && a.speed != 0.0) {
          const double on_path = model.time_to_reach(i, p, u);
          if (on_path <= dt) t = std::min(t, on_path);
        }
      }
      return t;
    };
    bool usable = true;
    double best = score({0.0, heading}, usable);
    Action best_action{0.0, heading};
    if (s.no_safe == NoSafeRule::search) {
      // The candidates no obstacle can reach within the step (by the reach
      // model): the search's moving model decides among them.
      if (best > dt) out.push_back(best_action);
      for (const double v : speeds) {
        if (v == 0.0) continue;
        for (const double offset : offsets) {
          const Action a{v, wrap_angle(heading + offset)};
          if (score(a, usable) > dt && usable) out.push_back(a);
        }
      }
      if (!out.empty()) return;
    }
    for (const double v : speeds) {
      if (v == 0.0) continue;
      for (const double offset : offsets) {
        const Action a{v, wrap_angle(heading + offset)};
        const double t = score(a, usable);
        if (usable && t > best + kEscapeTie) {
          best = t;
          best_action = a;
        }
      }
    }
    out.push_back(best_action);
  }

  /// Idea 3, evading early: of the root's VO-safe actions keep those after
  /// which one more VO-safe step exists in `second` (every action when none
  /// has one, so Algorithm 1's set is never emptied by this).
  void keep_two_step_safe(const Vec2& position) {
    two_step_kept.clear();
    for (const Action& a : actions) {
      if (a.speed == 0.0) continue;  // not in a constrained VO set; never filtered out alone
      const Vec2 end = position + a.speed * dt * unit(a.heading);
      vo_sets(second, end, a.heading, node_vo);
      if (node_vo.any_safe()) two_step_kept.push_back(a);
    }
    two_step_dropped = static_cast<int>(actions.size() - two_step_kept.size());
    if (!two_step_kept.empty() && two_step_dropped > 0) actions.swap(two_step_kept);
    else two_step_dropped = 0;
  }
  std::vector<Action> two_step_kept;
  int two_step_dropped = 0;
  VoWorld second;  ///< the world of the root's second step (two_step)

  int add_node(const Vec2& position, double heading, int depth, bool& trap) {
    actions.clear();
    trap = false;
    if (depth == 0) {
      vo_sets(observed, position, heading, root_vo);
      root_nothing_safe = !root_vo.any_safe();
      if (root_nothing_safe && s.no_safe != NoSafeRule::stop)
        time_to_reach_actions(position, heading, actions);
      else
        append_vo_actions(root_vo, heading, heading_count, offsets, speeds, heading_scratch,
                          actions);
      if (!root_nothing_safe && s.two_step != TwoStep::off) keep_two_step_safe(position);
    } else {
      const VoWorld& world =
          s.predicted_tree_vo ? level_worlds[std::min(depth, model.levels()) - 1] : observed;
      vo_sets(world, position, heading, node_vo);
      trap = !node_vo.any_safe();
      append_vo_actions(node_vo, heading, heading_count, offsets, speeds, heading_scratch,
                        actions);
    }
    Node n;
    n.position = position;
    n.heading = heading;
    n.first_edge = static_cast<int>(edges.size());
    n.edge_count = n.untried = static_cast<int>(actions.size());
    n.depth = depth;
    for (const Action& a : actions) {
      Edge e;
      e.action = a;
      edges.push_back(e);
    }
    nodes.push_back(n);
    deepest = std::max(deepest, depth);
    return static_cast<int>(nodes.size()) - 1;
  }

  int select(int node_index, Rng& rng) {
    const Node& n = nodes[node_index];
    const int begin = n.first_edge, end = begin + n.edge_count;
    if (n.untried > 0) {
      auto k = static_cast<int>(rng.below(static_cast<std::uint64_t>(n.untried)));
      for (int i = begin; i < end; ++i)
        if (edges[i].visits == 0 && k-- == 0) return i;
    }
    const double log_n = std::log(static_cast<double>(n.visits));
    double best = -std::numeric_limits<double>::infinity();
    int choice = begin;
    std::uint64_t ties = 0;
    for (int i = begin; i < end; ++i) {
      const double u = edges[i].q + s.c * std::sqrt(log_n / edges[i].visits);
      if (u > best) {
        best = u;
        choice = i;
        ties = 1;
      } else if (u == best && rng.below(++ties) == 0) {
        choice = i;
      }
    }
    return choice;
  }

  double rollout(Vec2 position, double heading, int first_k, int steps, Rng& rng) {
    double value = 0.0, discount = 1.0;
    for (int k = 0; k < steps; ++k) {
      const Action a = sample_free_action(position, heading, goal, max_turn, speeds.front(),
                                          speeds.back(), s.rollout, rng);
      const StepOutcome o = model.step(position, heading, a, first_k + k);
      value += discount * o.reward;
      if (o.terminal) break;
      discount *= s.gamma;
    }
    return value;
  }

  void simulate(Rng& rng) {
    path.clear();
    path_nodes.clear();
    int node = 0;
    double leaf = 0.0;
    for (;;) {
      if (nodes[node].depth >= s.depth) break;
      const int e = select(node, rng);
      path.push_back(e);
      path_nodes.push_back(node);
      if (edges[e].visits == 0) {
        --nodes[node].untried;
        Vec2 position = nodes[node].position;
        double heading = nodes[node].heading;
        const int depth = nodes[node].depth + 1;
        StepOutcome o = model.step(position, heading, edges[e].action, depth);
        if (!o.terminal) {
          bool trap = false;
          edges[e].child = add_node(position, heading, depth, trap);
          if (trap) {
            o.reward += s.trap_penalty;
            ++predicted_traps;
          }
          leaf = rollout(position, heading, depth + 1, s.depth - depth, rng);
        }
        edges[e].reward = o.reward;
        edges[e].terminal = o.terminal;
        break;
      }
      if (edges[e].terminal) break;
      node = edges[e].child;
    }
    double g = leaf;
    for (std::size_t k = path.size(); k-- > 0;) {
      Edge& e = edges[path[k]];
      g = e.reward + s.gamma * g;
      ++e.visits;
      e.q += (g - e.q) / e.visits;
      ++nodes[path_nodes[k]].visits;
    }
  }
};

MctsVoPlusPlanner::MctsVoPlusPlanner(const PlusSettings& settings)
    : search_(std::make_unique<Search>()) {
  search_->s = settings;
  search_->s.vo.fallback = VoFallback::stop;
}

MctsVoPlusPlanner::~MctsVoPlusPlanner() = default;

void MctsVoPlusPlanner::reset() { search_->tracker.reset(); }

PlanResult MctsVoPlusPlanner::plan(const Snapshot& snapshot, Rng& rng) {
  Search& t = *search_;
  const PlusSettings& s = t.s;
  const ProblemSpec& spec = snapshot.spec();
  VOMCTS_CHECK(spec.robot_limits.model == Kinematics::heading_jump,
               "mcts_vo_plus supports the heading_jump robot only");
  t.tracker.observe(snapshot, s.velocity_window);
  // The obstacles within range, in snapshot order: the model, Algorithm 1's
  // world and the predicted worlds index them alike.
  t.kept.clear();
  for (const ObstacleView& o : snapshot.obstacles)
    if (within_obstacle_range(snapshot.robot.position, o.position, s.vo.obstacle_range))
      t.kept.push_back(&o);
  t.observed.build(snapshot, s.vo);  // the same range test, the same order
  VOMCTS_CHECK(t.observed.x.size() == t.kept.size(), "mcts_vo_plus: obstacle range mismatch");
  t.model.build(snapshot, s, t.tracker, t.kept);
  t.level_worlds.resize(static_cast<std::size_t>(t.model.levels()));
  if (s.predicted_tree_vo)
    for (int d = 1; d <= t.model.levels(); ++d)
      t.model.vo_world(d, t.observed, t.level_worlds[static_cast<std::size_t>(d - 1)]);
  if (s.two_step != TwoStep::off) {
    // Worst case: Algorithm 1's discs grown by one more step of v_max; predicted:
    // Algorithm 1's inflation around the estimated position after one step.
    t.second.clear();
    for (std::size_t i = 0; i < t.kept.size(); ++i) {
      const ObstacleView& o = *t.kept[i];
      const double body = t.observed.body[i];
      const double r2 = t.observed.radius[i];
      if (s.two_step == TwoStep::worst_case)
        t.second.add_obstacle(o.position, r2 + o.max_speed * spec.dt, body);
      else
        t.second.add_obstacle(t.model.centre(1, i), r2 + t.model.spread(i) * spec.dt, body);
    }
    t.second.walls = t.observed.walls;
    t.second.wall_clearance = t.observed.wall_clearance;
    t.second.geometry = VoGeometry::endpoint;
    t.second.inside_stops = false;
  }
  t.two_step_dropped = 0;
  const std::size_t arcs = 2 * t.kept.size() + 3 * spec.walls.size();
  t.builder.reserve(arcs);
  ordinary_action_offsets(snapshot, t.offsets, t.speeds);
  t.heading_count = spec.action_space.heading_count;
  t.max_turn = snapshot.max_turn();
  t.dt = spec.dt;
  t.goal = spec.goal;
  t.forward_speed = snapshot.robot.max_speed;
  t.backward_speed = !t.speeds.empty() && t.speeds.front() < 0.0 ? t.speeds.front() : 0.0;
  t.deepest = 0;
  t.predicted_traps = 0;
  t.nodes.clear();
  t.edges.clear();
  t.nodes.reserve(static_cast<std::size_t>(s.simulations) + 1);
  bool trap = false;
  t.add_node(snapshot.robot.position, snapshot.robot.heading, 0, trap);
  for (int k = 0; k < s.simulations; ++k) t.simulate(rng);

  PlanResult result;
  const Node& root = t.nodes.front();
  const Edge* best = nullptr;
  int safe = 0;
  for (int i = root.first_edge; i < root.first_edge + root.edge_count; ++i) {
    const Edge& e = t.edges[i];
    result.stats.root_actions.push_back({e.action, e.q, e.visits});
    const double v = e.action.speed;
    safe += !t.root_nothing_safe &&
            (v == 0.0 || set_contains(v > 0.0 ? t.root_vo.forward : t.root_vo.backward,
                                      e.action.heading, 1e-9));
    if (e.visits > 0 && (!best || e.q > best->q || (e.q == best->q && e.visits > best->visits)))
      best = &e;
  }
  result.action = best ? best->action : t.edges[root.first_edge].action;
  auto& sc = result.stats.scalars;
  sc.set(plan_stat::simulations, s.simulations);
  sc.set(plan_stat::tree_size, static_cast<double>(t.nodes.size()));
  sc.set(plan_stat::tree_depth, t.deepest);
  sc.set(plan_stat::root_actions, root.edge_count);
  sc.set(plan_stat::safe_actions, safe);
  sc.set(plan_stat::best_q, best ? best->q : 0.0);
  sc.set(plan_stat::nothing_safe, t.root_nothing_safe ? 1.0 : 0.0);
  sc.set(plan_stat::predicted_traps, t.predicted_traps);
  sc.set(plan_stat::two_step_dropped, t.two_step_dropped);
  sc.set(plan_stat::obstacles_modelled, static_cast<double>(t.model.obstacle_count()));
  result.stats.safe_forward = t.root_vo.forward;
  result.stats.safe_backward = t.root_vo.backward;
  result.stats.vo_computed = true;
  return result;
}

std::vector<ParamSpec> mcts_vo_plus_param_specs() {
  // The MCTS and VO parameters of mcts_vo_tree, declared once there; this
  // planner's defaults differ for m and depth (chosen on paper.yaml seeds
  // 100..199), and it has no model_growth (its own moving model replaces it),
  // no time_budget and no vo_fallback (no_safe_rule replaces it).
  const PlusSettings d;  // every default is PlusSettings' own
  std::vector<ParamSpec> specs;
  for (ParamSpec& p : mcts_param_specs()) {
    if (p.name == "model_growth" || p.name == "time_budget" || p.name == "vo_fallback") continue;
    if (p.name == "simulations") p.default_value = std::to_string(d.simulations);
    if (p.name == "depth") p.default_value = std::to_string(d.depth);
    specs.push_back(std::move(p));
  }
  const std::vector<ParamSpec> own = {
      ParamSpec::integer("velocity_window", d.velocity_window, 0, 1000,
                         "idea 1: steps of position history per obstacle id for its velocity "
                         "estimate (0: none, obstacles static in the model)"),
      ParamSpec::real("uncertainty_speed", d.uncertainty_speed, 0.0, 100.0,
                      "idea 2: m/s, growth of a predicted obstacle disc (capped at its v_max)"),
      ParamSpec::choice("spread", "fixed", {"fixed", "measured"},
                        "idea 1: growth of a predicted disc: uncertainty_speed, or the RMS "
                        "deviation of the obstacle's per-step velocities in the window (>= 2 of them)"),
      ParamSpec::integer("horizon", d.horizon, 1, 1000,
                         "idea 2: steps over which the prediction moves and grows"),
      ParamSpec::choice("tree_vo", "predicted", {"predicted", "observed"},
                        "idea 2: VO below the root on the predicted world or, as MCTS_VO_TREE, "
                        "on the observed one"),
      ParamSpec::real("trap_penalty", d.trap_penalty, -1e6, 0.0,
                      "idea 2: reward added on entering a node the predicted VO leaves nothing safe"),
      ParamSpec::real("evade_time", d.evade_time, 0.0, 100.0,
                      "idea 3: s; > 0 charges threat_weight per simulated step within an "
                      "obstacle's v_max reach of this many seconds"),
      ParamSpec::real("threat_weight", d.threat_weight, 0.0, 1e6,
                      "idea 3: reward subtracted per simulated step within that reach"),
      ParamSpec::choice("no_safe_rule", "search", {"search", "time_to_reach", "stop"},
                        "idea 3: root with nothing VO-safe: the latest-reached action, every "
                        "action touching nothing (the search decides), or stop (Algorithm 1)"),
      ParamSpec::choice("reach_model", "predicted", {"predicted", "worst_case"},
                        "idea 3: time to reach along the estimate with its spread, or at v_max "
                        "straight at the robot"),
      ParamSpec::real("reach_spread", d.reach_spread, 0.0, 100.0,
                      "idea 3: m/s, least growth of the predicted discs the time to reach uses "
                      "(capped at v_max; 0: the model's spread)"),
      ParamSpec::boolean("reach_path", d.reach_path,
                         "idea 3: the time to reach also counts an obstacle crossing the step's "
                         "path (moving with the robot), not only the end point"),
      ParamSpec::choice("two_step", "predicted", {"predicted", "worst_case", "off"},
                        "idea 3: keep the root's VO-safe actions after which a VO-safe step "
                        "exists (worst case: discs grown by v_max; predicted: at the estimate)"),
  };
  specs.insert(specs.end(), own.begin(), own.end());
  return specs;
}

PlusSettings plus_settings_from(const Params& p) {
  PlusSettings s;
  s.simulations = static_cast<int>(p.integer("simulations"));
  s.c = p.real("c");
  s.gamma = p.real("gamma");
  s.depth = static_cast<int>(p.integer("depth"));
  s.rollout.epsilon = p.real("epsilon");
  s.rollout.half_width = p.real("rollout_half_width");
  s.vo.geometry = vo_geometry_from_string(p.text("vo_geometry"));
  s.vo.safety_margin = p.real("safety_margin");
  s.vo.obstacle_range = p.real("obstacle_range");
  s.vo.inside_stops = p.boolean("vo_inside_stops");
  s.vo.fallback = VoFallback::stop;
  s.velocity_window = static_cast<int>(p.integer("velocity_window"));
  s.uncertainty_speed = p.real("uncertainty_speed");
  s.horizon = static_cast<int>(p.integer("horizon"));
  s.predicted_tree_vo = p.text("tree_vo") == "predicted";
  s.trap_penalty = p.real("trap_penalty");
  s.evade_time = p.real("evade_time");
  s.threat_weight = p.real("threat_weight");
  s.no_safe = no_safe_rule_from_string(p.text("no_safe_rule"));
  s.predicted_reach = p.text("reach_model") == "predicted";
  s.reach_path = p.boolean("reach_path");
  s.reach_spread = p.real("reach_spread");
  s.two_step = two_step_from_string(p.text("two_step"));
  s.measured_spread = p.text("spread") == "measured";
  return s;
}

void append_mcts_vo_plus_planners(std::vector<PlannerInfo>& out) {
  out.push_back({"mcts_vo_plus",
                 "MCTS_VO_TREE + velocity estimates, a moving model and a no-safe-action rule "
                 "(beyond the paper, docs/mcts_vo_plus.md)",
                 mcts_vo_plus_param_specs(), [](const Params& p) {
                   return std::make_unique<MctsVoPlusPlanner>(plus_settings_from(p));
                 }});
}

}  // namespace vomcts
