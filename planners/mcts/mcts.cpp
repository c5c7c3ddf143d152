#include "planners/mcts/mcts.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "planners/vo/escape.hpp"
#include "planners/vo/primitive_vo.hpp"
#include "planners/stat_keys.hpp"

namespace vomcts {

namespace {

/// A state reached in the tree. Its actions are edges[first_edge, first_edge + edge_count).
struct Node {
  Vec2 position = Vec2::Zero();  ///< m
  double heading = 0.0;          ///< rad
  int first_edge = 0;
  int edge_count = 0;
  int untried = 0;  ///< edges never selected yet
  int visits = 0;   ///< N(s)
  int depth = 0;    ///< root 0
  double speed = 0.0;      ///< m/s, rate models: v held into this state (the window's centre)
  double turn_rate = 0.0;  ///< rad/s, rate models: omega held into this state
};

/// An action of a node with its statistics and, once tried, its transition.
struct Edge {
  Action action;
  double q = 0.0;       ///< mean discounted return Q(s, a)
  double reward = 0.0;  ///< reward of the (deterministic) transition, once tried
  int visits = 0;       ///< N(s, a)
  int child = -1;       ///< node reached, once tried and not terminal
  bool terminal = false;
};

struct PathEntry {
  int node = 0;
  int edge = 0;
};

}  // namespace

struct MctsPlanner::Search {
  MctsSettings s;
  PlanningModel model;
  VelocityObstacles vo;
  VoHeadings root_vo, node_vo, rollout_vo;  ///< scratch, reused
  std::vector<Node> nodes;                  ///< the node pool: cleared per step, capacity kept
  std::vector<Edge> edges;
  std::vector<PathEntry> path;
  std::vector<Action> actions;
  std::vector<double> heading_scratch;
  std::vector<double> offsets, speeds;  ///< the ordinary action set, relative to the heading
  int heading_count = 11;
  double max_turn = 1.9;
  Vec2 goal = Vec2::Zero();
  int deepest = 0;
  // Rate models (unicycle, diff_drive): motion primitives instead of headings.
  bool rates = false;
  RobotLimits limits;
  RobotState robot_template;  ///< the snapshot's robot: limits and radius for the windows
  ActionSpaceSpec action_space;
  double dt = 1.0;
  PrimitiveVo primitive_vo;
  std::vector<Action> primitives;

  RobotState state_at(const Vec2& position, double heading, double speed, double turn_rate) const {
    RobotState r = robot_template;
    r.position = position;
    r.heading = heading;
    r.speed = speed;
    r.turn_rate = turn_rate;
    return r;
  }

  /// The primitives reachable from the state; with VO in the tree the safe
  /// ones, or the braking primitive alone when none is.
  void primitive_actions(const RobotState& r, bool vo_filter, std::vector<Action>& out) {
    build_primitives(r, limits, dt, action_space.primitive_speeds, action_space.primitive_turn_rates,
                     action_space.primitive_wheel_speeds, primitives);
    out.clear();
    if (!vo_filter) {
      out = primitives;
      return;
    }
    if (primitive_vo.filter(vo.world(), r.position, r.heading, limits, dt, primitives, out) == 0)
      out.push_back(braking_primitive(r, limits, dt));
  }

  /// Adds a node for (position, heading) with its action set; VO for it is
  /// taken from `known` when given (the root's, computed once).
  int add_node(const Vec2& position, double heading, int depth, const VoHeadings* known,
               double speed = 0.0, double turn_rate = 0.0) {
    actions.clear();
    if (rates) {
      primitive_actions(state_at(position, heading, speed, turn_rate), s.vo_tree, actions);
    } else if (s.vo_tree) {
      if (!known) {
        vo.compute(position, heading, node_vo);
        known = &node_vo;
      }
      append_vo_actions(*known, heading, heading_count, offsets, speeds, heading_scratch, actions);
    } else {
      append_ordinary_actions(heading, offsets, speeds, actions);
    }
    Node n;
    n.position = position;
    n.heading = heading;
    n.first_edge = static_cast<int>(edges.size());
    n.edge_count = n.untried = static_cast<int>(actions.size());
    n.depth = depth;
    n.speed = speed;
    n.turn_rate = turn_rate;
    for (const Action& a : actions) {
      Edge e;
      e.action = a;
      edges.push_back(e);
    }
    nodes.push_back(n);
    deepest = std::max(deepest, depth);
    return static_cast<int>(nodes.size()) - 1;
  }

  /// Untried actions first, uniformly at random; then UCB1, exact ties broken at random.
  int select(int node_index, Rng& rng) {
    const Node& n = nodes[node_index];
    const int begin = n.first_edge;
    const int end = begin + n.edge_count;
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
      const Edge& e = edges[i];
      const double u = e.q + s.c * std::sqrt(log_n / e.visits);
      if (u > best) {
        best = u;
        choice = i;
        ties = 1;
      } else if (u == best && rng.below(++ties) == 0) {
        choice = i;  // reservoir: each tied edge equally likely
      }
    }
    return choice;
  }

  /// `steps` steps from (position, heading), the first of them simulated step `first_k`.
  template <bool kVo>
  double rollout(Vec2 position, double heading, int first_k, int steps, Rng& rng) {
    double value = 0.0;
    double discount = 1.0;
    const double min_speed = speeds.front();
    const double max_speed = speeds.back();
    for (int k = 0; k < steps; ++k) {
      Action a;
      if constexpr (kVo) {
        vo.compute_forward_first(position, heading, rollout_vo);
        const double goal_direction =
            std::atan2(goal.y() - position.y(), goal.x() - position.x());
        a = sample_vo_action(rollout_vo, goal_direction, s.rollout, rng);
      } else {
        a = sample_free_action(position, heading, goal, max_turn, min_speed, max_speed, s.rollout,
                               rng);
      }
      const StepOutcome o = model.step(position, heading, a, first_k + k);
      value += discount * o.reward;
      if (o.terminal) break;
      discount *= s.gamma;
    }
    return value;
  }

  /// The rollout of a rate model: the (v, omega) state is carried along, so
  /// that each step's window is the reachable one.
  template <bool kVo>
  double rate_rollout(Vec2 position, double heading, BodyRate rate, int first_k, int steps,
                      Rng& rng) {
    double value = 0.0;
    double discount = 1.0;
    for (int k = 0; k < steps; ++k) {
      const RobotState r = state_at(position, heading, rate.v, rate.omega);
      Action a;
      if constexpr (kVo) {
        primitive_actions(r, true, rollout_primitives);
        const double goal_direction = std::atan2(goal.y() - position.y(), goal.x() - position.x());
        a = sample_safe_primitive(rollout_primitives, position, heading, limits, dt, goal_direction,
                                  s.rollout, rng);
      } else {
        a = sample_free_rate_action(r, limits, dt, goal, s.rollout, rng);
      }
      rate = body_rate(a, limits);
      const StepOutcome o = model.step(position, heading, a, first_k + k);
      value += discount * o.reward;
      if (o.terminal) break;
      discount *= s.gamma;
    }
    return value;
  }
  std::vector<Action> rollout_primitives;

  void simulate(Rng& rng) {
    path.clear();
    int node = 0;
    double leaf = 0.0;  // return from below the last edge on the path
    for (;;) {
      if (nodes[node].depth >= s.depth) break;
      const int e = select(node, rng);
      path.push_back({node, e});
      if (edges[e].visits == 0) {
        // First try of this action: simulate its transition, add the node
        // it leads to (the one node of this simulation), roll out from it.
        --nodes[node].untried;
        Vec2 position = nodes[node].position;
        double heading = nodes[node].heading;
        const int depth = nodes[node].depth + 1;
        const StepOutcome o = model.step(position, heading, edges[e].action, depth);
        edges[e].reward = o.reward;
        edges[e].terminal = o.terminal;
        if (!o.terminal) {
          const int steps = s.depth - depth;
          if (rates) {
            const BodyRate rate = body_rate(edges[e].action, limits);
            edges[e].child = add_node(position, heading, depth, nullptr, rate.v, rate.omega);
            leaf = s.vo_rollout ? rate_rollout<true>(position, heading, rate, depth + 1, steps, rng)
                                : rate_rollout<false>(position, heading, rate, depth + 1, steps, rng);
          } else {
            edges[e].child = add_node(position, heading, depth, nullptr);
            leaf = s.vo_rollout ? rollout<true>(position, heading, depth + 1, steps, rng)
                                : rollout<false>(position, heading, depth + 1, steps, rng);
          }
        }
        break;
      }
      if (edges[e].terminal) break;
      node = edges[e].child;
    }
    double g = leaf;
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      Edge& e = edges[it->edge];
      g = e.reward + s.gamma * g;
      ++e.visits;
      e.q += (g - e.q) / e.visits;
      ++nodes[it->node].visits;
    }
  }
};

MctsPlanner::MctsPlanner(std::string name, const MctsSettings& settings)
    : name_(std::move(name)), search_(std::make_unique<Search>()) {
  search_->s = settings;
}

MctsPlanner::~MctsPlanner() = default;

PlanResult MctsPlanner::plan(const Snapshot& snapshot, Rng& rng) {
  Search& t = *search_;
  const MctsSettings& s = t.s;
  const ProblemSpec& spec = snapshot.spec();
  t.model.build(snapshot, s.vo.obstacle_range, s.model_growth, s.depth);
  t.vo.reset(snapshot, s.vo);
  ordinary_action_offsets(snapshot, t.offsets, t.speeds);
  t.heading_count = spec.action_space.heading_count;
  t.max_turn = snapshot.max_turn();
  t.goal = spec.goal;
  t.deepest = 0;
  t.rates = spec.robot_limits.model != Kinematics::heading_jump;
  t.limits = spec.robot_limits;
  t.robot_template = snapshot.robot;
  t.action_space = spec.action_space;
  t.dt = spec.dt;
  t.nodes.clear();
  t.edges.clear();
  const bool anytime = s.time_budget > 0.0;
  if (!anytime) {
    // One node per simulation plus the root; grows only past the largest m seen.
    const std::size_t per_node =
        std::max(t.offsets.size() * t.speeds.size(), 2 * static_cast<std::size_t>(t.heading_count));
    t.nodes.reserve(static_cast<std::size_t>(s.simulations) + 1);
    // A path is at most one edge per tree level: escape's one-action nodes
    // can make the tree a chain of depth m.
    t.path.reserve(static_cast<std::size_t>(std::min(s.simulations, s.depth)) + 1);
    t.edges.reserve((static_cast<std::size_t>(s.simulations) + 1) * per_node);
  }
  if (t.rates) {
    t.add_node(snapshot.robot.position, snapshot.robot.heading, 0, nullptr, snapshot.robot.speed,
               snapshot.robot.turn_rate);
  } else {
    t.vo.compute(snapshot.robot.position, snapshot.robot.heading, t.root_vo);
    t.add_node(snapshot.robot.position, snapshot.robot.heading, 0, &t.root_vo);
  }

  long simulations = 0;
  if (anytime) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const std::chrono::duration<double> budget(s.time_budget);
    do {
      t.simulate(rng);
      ++simulations;
    } while (Clock::now() - start < budget);
  } else {
    for (; simulations < s.simulations; ++simulations) t.simulate(rng);
  }

  PlanResult result;
  const Node& root = t.nodes.front();
  const Edge* best = nullptr;
  int safe = 0;
  for (int i = root.first_edge; i < root.first_edge + root.edge_count; ++i) {
    const Edge& e = t.edges[i];
    result.stats.root_actions.push_back({e.action, e.q, e.visits});
    const double v = e.action.speed;
    if (t.rates)
      safe += t.primitive_vo.arc_safe(t.vo.world(), snapshot.robot.position, snapshot.robot.heading,
                                      body_rate(e.action, t.limits), spec.dt);
    else
      safe += v == 0.0 || set_contains(v > 0.0 ? t.root_vo.forward : t.root_vo.backward,
                                       e.action.heading, 1e-9);
    if (e.visits > 0 &&
        (!best || e.q > best->q || (e.q == best->q && e.visits > best->visits)))
      best = &e;
  }
  result.action = best ? best->action : t.edges[root.first_edge].action;
  auto& sc = result.stats.scalars;
  sc.set(plan_stat::simulations, static_cast<double>(simulations));
  sc.set(plan_stat::tree_size, static_cast<double>(t.nodes.size()));
  sc.set(plan_stat::tree_depth, t.deepest);
  sc.set(plan_stat::root_actions, root.edge_count);
  sc.set(plan_stat::safe_actions, safe);
  sc.set(plan_stat::best_q, best ? best->q : 0.0);
  sc.set(plan_stat::obstacles_modelled, static_cast<double>(t.model.obstacle_count()));
  if (t.rates) return result;  // the heading intervals below are heading_jump's picture
  add_fallback_stats(t.root_vo, result.stats);
  result.stats.safe_forward = t.root_vo.forward;
  result.stats.safe_backward = t.root_vo.backward;
  result.stats.vo_computed = true;
  return result;
}

std::vector<ParamSpec> mcts_param_specs() {
  const MctsSettings d;  // the defaults, stated once in mcts.hpp
  std::vector<ParamSpec> specs = {
      ParamSpec::integer("simulations", d.simulations, 1, 10000000, "m: simulations per step"),
      ParamSpec::real("c", d.c, 0.0, 1e9, "UCB1 exploration constant"),
      ParamSpec::real("gamma", d.gamma, 0.0, 1.0, "discount of simulated returns"),
      ParamSpec::integer("depth", d.depth, 1, 100000, "steps per simulation: tree depth + rollout"),
      ParamSpec::real("epsilon", d.rollout.epsilon, 0.0, 1.0,
                      "rollout: probability of a uniform instead of a goal-directed action"),
      ParamSpec::real("rollout_half_width", d.rollout.half_width, 0.0, kPi,
                      "rollout: rad, goal-directed headings lie within goal direction +- this"),
      ParamSpec::real("model_growth", d.model_growth, 0.0, 3600.0,
                      "s: cap on the time for which a modelled obstacle's disc grows by v_max per "
                      "simulated second (0: static, the paper's model; beyond the paper)"),
      ParamSpec::real("time_budget", d.time_budget, 0.0, 3600.0,
                      "s per step; > 0 runs simulations until spent (anytime; not reproducible)"),
  };
  for (ParamSpec& p : vo_param_specs()) specs.push_back(std::move(p));
  return specs;
}

MctsSettings mcts_settings_from(const Params& p, bool vo_tree, bool vo_rollout) {
  MctsSettings s;
  s.simulations = static_cast<int>(p.integer("simulations"));
  s.c = p.real("c");
  s.gamma = p.real("gamma");
  s.depth = static_cast<int>(p.integer("depth"));
  s.rollout.epsilon = p.real("epsilon");
  s.rollout.half_width = p.real("rollout_half_width");
  s.vo = vo_settings_from(p);
  s.model_growth = p.real("model_growth");
  s.time_budget = p.real("time_budget");
  s.vo_tree = vo_tree;
  s.vo_rollout = vo_rollout;
  return s;
}

void append_mcts_planners(std::vector<PlannerInfo>& out) {
  struct Variant {
    const char* name;
    const char* doc;
    bool tree;
    bool rollout;
  };
  const Variant variants[] = {
      {"mcts", "MCTS without VO (the paper's baseline)", false, false},
      {"mcts_vo_tree", "MCTS with VO pruning tree actions (the paper's method)", true, false},
      {"mcts_vo_rollout", "MCTS with VO in the rollout policy only", false, true},
      {"mcts_vo2", "MCTS with VO in the tree and the rollout", true, true},
  };
  for (const Variant& v : variants) {
    const std::string name = v.name;
    const bool tree = v.tree;
    const bool rollout = v.rollout;
    out.push_back({name, v.doc, mcts_param_specs(), [name, tree, rollout](const Params& p) {
                     return std::make_unique<MctsPlanner>(name,
                                                          mcts_settings_from(p, tree, rollout));
                   }});
  }
}

}  // namespace vomcts
