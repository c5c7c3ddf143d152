#include "sim/world.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>

#include "core/error.hpp"
#include "core/kinematics.hpp"
#include "sim/behaviours.hpp"
#include "sim/crowd/crowd.hpp"

namespace vomcts {

namespace {

// Fixture user data: which body a fixture belongs to.
constexpr std::uintptr_t kRobotTag = 1;
std::uintptr_t obstacle_tag(std::size_t index) { return 2 + 2 * index; }
std::uintptr_t wall_tag(std::size_t index) { return 3 + 2 * index; }

/// m of slack in the broad phase below, far more than float rounding.
constexpr double kBroadPhaseMargin = 0.05;

b2Vec2 to_b2(const Vec2& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y())}; }

/// Collects the robot's contacts as Box2D reports them, and switches every
/// contact's response off: the robot follows its commanded motion exactly and
/// the episode loop, not the solver, decides what a contact means. Nothing
/// here touches the world (it is locked inside callbacks).
class ContactCollector final : public b2ContactListener {
 public:
  struct Begin {
    std::uintptr_t other = 0;
    int call = 0;  ///< which b2World::Step call of the macro-step reported it
  };
  void BeginContact(b2Contact* c) override {
    const auto a = c->GetFixtureA()->GetUserData().pointer;
    const auto b = c->GetFixtureB()->GetUserData().pointer;
    if (a == kRobotTag) begins.push_back({b, call}), touching.insert(b);
    else if (b == kRobotTag) begins.push_back({a, call}), touching.insert(a);
  }
  void EndContact(b2Contact* c) override {
    const auto a = c->GetFixtureA()->GetUserData().pointer;
    const auto b = c->GetFixtureB()->GetUserData().pointer;
    if (a == kRobotTag) touching.erase(b);
    else if (b == kRobotTag) touching.erase(a);
  }
  void PreSolve(b2Contact* c, const b2Manifold*) override { c->SetEnabled(false); }
  std::vector<Begin> begins;
  std::set<std::uintptr_t> touching;  ///< bodies in touch with the robot now
  int call = 0;
};

struct ObstacleSlot {
  ObstacleSpec spec;
  std::unique_ptr<ObstacleBehaviour> behaviour;
  b2Body* body = nullptr;
  bool present = true;
  /// Finished at its step-end position: moves during this step (so its
  /// contacts count) and is removed before the step-end check (§1-§2).
  bool leaving = false;
  Vec2 position = Vec2::Zero();  ///< at the current step start
  Vec2 target = Vec2::Zero();    ///< at the current step end (valid during step())
  Vec2 step_start = Vec2::Zero();  ///< at the last step's start
  std::optional<Vec2> velocity;  ///< m/s over the last step (none before the first)
  /// A crowd member's path through the step (Crowd::path: pieces + 1 points),
  /// when it has more than one piece; else null and the body moves straight.
  const Vec2* path = nullptr;
  int pieces = 1;
  std::optional<Vec2> pending;  ///< next() of a non-member, asked before the crowd updates

  /// Where it is a fraction f in [0, 1] into the step (from step_start).
  Vec2 position_at(double f) const {
    if (!path) return step_start + f * (target - step_start);
    const double x = f * pieces;
    const int k = std::clamp(static_cast<int>(x), 0, pieces - 1);
    return path[k] + (x - k) * (path[k + 1] - path[k]);
  }
  /// m/s, a fraction f into the step (the piece it is on; at a piece's end, that piece).
  Vec2 velocity_at(double f, double dt) const {
    if (!path) return (target - step_start) / dt;
    const int k = std::clamp(static_cast<int>(std::ceil(f * pieces)) - 1, 0, pieces - 1);
    return (path[k + 1] - path[k]) * (pieces / dt);
  }
  /// m walked over the step (its path's length).
  double travel() const {
    if (!path) return (target - step_start).norm();
    double d = 0.0;
    for (int k = 0; k < pieces; ++k) d += (path[k + 1] - path[k]).norm();
    return d;
  }
  /// m, the longest piece (the speed check compares it with max_speed dt / pieces).
  double longest_piece() const {
    if (!path) return (target - step_start).norm();
    double d = 0.0;
    for (int k = 0; k < pieces; ++k) d = std::max(d, (path[k + 1] - path[k]).norm());
    return d;
  }
};

/// The robot's motion over one macro-step: straight (heading_jump) or on the
/// exact arc of a held body rate (unicycle, diff_drive).
struct RobotMotion {
  Vec2 p0 = Vec2::Zero();    ///< m, at the step start
  Vec2 p1 = Vec2::Zero();    ///< m, at the step end
  double heading0 = 0.0;     ///< rad, the heading the motion starts from (heading_jump: the new one)
  BodyRate rate;             ///< arcs only
  bool arc = false;
  Vec2 straight_velocity = Vec2::Zero();  ///< m/s, heading_jump only
  double dt = 1.0;

  /// Where the robot is a fraction f in [0, 1] into the step.
  Vec2 position_at(double f) const {
    if (!arc) return p0 + f * (p1 - p0);
    Vec2 p = p0;
    double h = heading0;
    advance_on_arc(p, h, rate, f * dt);
    return p;
  }
  Vec2 velocity_at(double f) const {
    return arc ? Vec2(rate.v * unit(heading0 + rate.omega * f * dt)) : straight_velocity;
  }
};

}  // namespace

struct World::Impl {
  Scenario scenario;
  std::uint64_t seed = 0;
  ProblemSpec problem;
  b2World world{b2Vec2(0.0f, 0.0f)};
  ContactCollector collector;
  b2Body* robot_body = nullptr;
  RobotState robot;  // position, heading, speed kept in double
  std::vector<ObstacleSlot> obstacles;
  // What a planner sees at the start of steps seen_first, seen_first + 1, ...:
  // only the last sensing_latency + 1 are kept (a 600,000-step episode kept
  // all of them, ~2 KB per step with 40 obstacles).
  std::vector<std::vector<ObstacleView>> seen;
  int seen_first = 0;
  std::vector<ObstacleSpec> resolved;           // as placed for this seed
  std::shared_ptr<Crowd> crowd;                 // the reacting pedestrians, if any
  int step = 0;

  Impl(const Scenario& s, std::uint64_t sd) : scenario(s), seed(sd) {
    problem.map = s.map;
    problem.walls = s.all_walls();
    problem.goal = s.robot.goal;
    problem.dt = s.episode.dt;
    problem.max_steps = s.episode.max_steps;
    problem.reward = s.reward;
    problem.action_space = s.episode.action_space;
    problem.robot_limits = s.robot.limits;

    robot.position = s.robot.start;
    robot.heading = wrap_angle(s.robot.heading);
    robot.speed = 0.0;
    robot.radius = s.robot.radius;
    robot.max_speed = s.robot.max_speed;
    robot.min_speed = s.robot.min_speed;
    robot.max_turn_rate = s.robot.max_turn_rate;

    world.SetContactListener(&collector);
    world.SetAllowSleeping(false);
    world.SetContinuousPhysics(false);  // contacts are disabled; no TOI stops wanted

    // Walls: one static body, one edge fixture per segment. The edge's skin
    // (b2_polygonRadius) is set to 0 so a contact means exactly distance <= r.
    b2BodyDef wall_def;
    b2Body* walls = world.CreateBody(&wall_def);
    for (std::size_t i = 0; i < problem.walls.size(); ++i) {
      b2EdgeShape edge;
      edge.SetTwoSided(to_b2(problem.walls[i].a), to_b2(problem.walls[i].b));
      edge.m_radius = 0.0f;
      b2FixtureDef fd;
      fd.shape = &edge;
      fd.userData.pointer = wall_tag(i);
      walls->CreateFixture(&fd);
    }

    b2BodyDef rd;
    rd.type = b2_dynamicBody;
    rd.fixedRotation = true;
    rd.bullet = true;
    rd.position = to_b2(robot.position);
    robot_body = world.CreateBody(&rd);
    robot_body->SetSleepingAllowed(false);
    b2CircleShape disc;
    disc.m_radius = static_cast<float>(robot.radius);
    b2FixtureDef fd;
    fd.shape = &disc;
    fd.density = 1.0f;
    fd.userData.pointer = kRobotTag;
    robot_body->CreateFixture(&fd);

    resolved = resolve_obstacles(s, seed);
    crowd = Crowd::make(resolved, s.map, problem.walls, s.episode.dt, s.crowd_update_period, seed);
    for (ObstacleSpec spec : resolved) {
      ObstacleSlot slot;
      const std::size_t index = obstacles.size();
      slot.behaviour = crowd && crowd->is_member(index) ? crowd->member(index)
                                                        : make_behaviour(spec, s.map, s.episode.dt, seed);
      slot.position = spec.position;
      slot.step_start = spec.position;
      slot.target = spec.position;
      slot.present = slot.behaviour->starts_present() && !slot.behaviour->finished(slot.position);
      b2BodyDef od;
      od.type = b2_kinematicBody;
      od.position = to_b2(spec.position);
      od.enabled = slot.present;
      slot.body = world.CreateBody(&od);
      b2CircleShape c;
      c.m_radius = static_cast<float>(spec.radius);
      b2FixtureDef ofd;
      ofd.shape = &c;
      ofd.userData.pointer = obstacle_tag(obstacles.size());
      slot.body->CreateFixture(&ofd);
      slot.spec = std::move(spec);
      obstacles.push_back(std::move(slot));
    }
    seen.push_back(current_view());
  }

  std::vector<ObstacleView> current_view() const {
    std::vector<ObstacleView> v;
    v.reserve(obstacles.size());
    for (const ObstacleSlot& o : obstacles)
      if (o.present) v.push_back({o.spec.id, o.position, o.spec.radius, o.spec.max_speed});
    return v;
  }

  /// Where the step-end check of the reference would see the robot touching
  /// `tag`'s body, given end positions.
  bool step_end_overlap(std::uintptr_t tag, const Vec2& p) const {
    if (tag % 2 == 0) {
      const ObstacleSlot& o = obstacles[(tag - 2) / 2];
      return o.present && !o.leaving && discs_touch(o.target, p, robot.radius + o.spec.radius);
    }
    const std::size_t wall = (tag - 3) / 2;
    if (wall < 4) return !problem.map.contains_disc(p, robot.radius) &&
                         distance_to_segment(problem.walls[wall], p) <= robot.radius;
    return distance_to_segment(problem.walls[wall], p) <= robot.radius;
  }

  ContactEvent make_contact(std::uintptr_t tag, int substep, const RobotMotion& motion,
                            bool moving) const {
    const int S = scenario.episode.substeps;
    const double f = static_cast<double>(substep) / S;
    const Vec2 pr = motion.position_at(f);
    const Vec2 robot_velocity = motion.velocity_at(f);
    ContactEvent c;
    c.step = step;
    c.substep = substep;
    c.time = (step + f) * problem.dt;
    c.robot_moving = moving;
    Vec2 other_velocity = Vec2::Zero();
    Vec2 toward;
    if (tag % 2 == 0) {
      const ObstacleSlot& o = obstacles[(tag - 2) / 2];
      c.kind = BodyKind::obstacle;
      c.body_id = o.spec.id;
      const Vec2 po = o.position_at(f);
      other_velocity = o.velocity_at(f, problem.dt);
      toward = po - pr;
    } else {
      const std::size_t wall = (tag - 3) / 2;
      c.kind = BodyKind::wall;
      c.body_id = static_cast<int>(wall);
      c.border_wall = wall < 4;
      toward = closest_point(problem.walls[wall], pr) - pr;
    }
    const double len = toward.norm();
    c.normal = len > 0.0 ? Vec2(toward / len) : Vec2(unit(robot.heading));
    c.point = pr + robot.radius * c.normal;
    const double robot_part = std::max(0.0, robot_velocity.dot(c.normal));
    const double other_part = std::max(0.0, -other_velocity.dot(c.normal));
    c.closing_speed = robot_velocity.dot(c.normal) - other_velocity.dot(c.normal);
    if (robot_part + other_part > 0.0) {
      c.robot_share = robot_part / (robot_part + other_part);
      c.obstacle_share = other_part / (robot_part + other_part);
    }
    return c;
  }

  /// The crowd reads the state at the step start (every present obstacle, the
  /// robot moving at the velocity of its last action) and where the others
  /// (their targets are known) and the robot go during the step.
  void update_crowd(const RobotMotion& motion, const std::vector<char>& moving) {
    const int K = crowd->updates_per_step();
    crowd_positions.resize(obstacles.size());
    crowd_present.resize(obstacles.size());
    crowd_targets.resize(obstacles.size());
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      crowd_positions[i] = obstacles[i].position;
      crowd_present[i] = obstacles[i].present;
      crowd_targets[i] = obstacles[i].target;
    }
    crowd_robot_path.resize(static_cast<std::size_t>(K) + 1);
    crowd_robot_path[0] = robot.position;
    for (int k = 1; k <= K; ++k) crowd_robot_path[static_cast<std::size_t>(k)] = motion.position_at(static_cast<double>(k) / K);
    CrowdInput in;
    in.positions = &crowd_positions;
    in.present = &crowd_present;
    in.targets = &crowd_targets;
    in.moving = &moving;
    in.robot_path = &crowd_robot_path;
    in.robot_velocity = robot.speed * unit(robot.heading);
    in.robot_radius = robot.radius;
    crowd->update(in);
  }
  std::vector<Vec2> crowd_positions, crowd_targets, crowd_robot_path;
  std::vector<char> crowd_present, crowd_moving;

  WorldStepResult advance(const Action& action) {
    WorldStepResult result;
    const int S = scenario.episode.substeps;
    const double dt = problem.dt;
    const float h = static_cast<float>(dt / S);

    // The world owns what the robot can do: the command is checked against
    // the model and its limits before anything moves.
    const LimitCheck check = enforce_limits(action, robot, problem.robot_limits, dt);
    result.executed = check.executed;
    if (check.invalid || (check.clamped && scenario.robot.strict_limits)) {
      // Nothing moves: the executed command is the model's zero. A record
      // cannot hold a non-finite request; its warning names it instead.
      if (action_is_finite(action)) result.requested = action;
      result.executed = zero_command(problem.robot_limits.model, robot.heading);
      result.event = StepEvent::invalid_action;
      result.warnings.push_back(check.invalid ? "command refused: " + check.reason
                                              : "command outside the limits (strict_limits): " +
                                                    check.reason);
      return result;
    }
    if (check.clamped) {
      result.requested = action;
      result.warnings.push_back("command clamped to the robot's limits: " + check.reason);
    }
    const Action& a = check.executed;
    RobotMotion motion;
    motion.dt = dt;
    motion.p0 = robot.position;
    if (a.model == Kinematics::heading_jump) {
      motion.heading0 = a.heading;
      motion.straight_velocity = a.speed * unit(a.heading);
      motion.p1 = motion.p0 + dt * motion.straight_velocity;
    } else {
      motion.arc = true;
      motion.heading0 = robot.heading;
      motion.rate = body_rate(a, problem.robot_limits);
      motion.p1 = motion.p0;
      double end_heading = robot.heading;
      advance_on_arc(motion.p1, end_heading, motion.rate, dt);
    }
    const Vec2 p0 = motion.p0;
    const Vec2 p1 = motion.p1;
    const double travel_speed = std::abs(motion.arc ? motion.rate.v : a.speed);

    // Every obstacle's step-end position first, from the same start state:
    // the others' first, then the crowd's, whose later updates see the others
    // on their way (a behaviour's next() depends on its own state only).
    for (ObstacleSlot& o : obstacles) o.step_start = o.position;
    if (crowd) {
      crowd_moving.assign(obstacles.size(), 0);
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        ObstacleSlot& o = obstacles[i];
        if (!o.present || crowd->is_member(i)) continue;
        o.pending = o.behaviour->next(step, o.position);
        if (o.pending) o.target = *o.pending, crowd_moving[i] = 1;
      }
      update_crowd(motion, crowd_moving);
    }
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      ObstacleSlot& o = obstacles[i];
      if (!o.present) continue;
      const bool member = crowd && crowd->is_member(i);
      const std::optional<Vec2> next = crowd && !member ? o.pending : o.behaviour->next(step, o.position);
      if (!next) {
        o.present = false;
        o.body->SetEnabled(false);
        continue;
      }
      o.target = *next;
      if (member && crowd->updates_per_step() > 1) o.path = crowd->path(i), o.pieces = crowd->updates_per_step();
      o.leaving = o.behaviour->finished(o.target);
      if (o.longest_piece() > o.spec.max_speed * dt / o.pieces * (1.0 + 1e-9) + 1e-12)
        result.warnings.push_back(detail::concat("obstacle ", o.spec.id, " moved faster than its max_speed ",
                                                 o.spec.max_speed, " m/s"));
      // Conservative broad phase: an obstacle whose disc cannot reach the
      // robot's within this step (both move straight, at known speeds) sleeps
      // through the sub-steps and is moved to its step-end position afterwards.
      // Box2D skips sleeping bodies in its solver, which keeps a macro-step cheap.
      // An arc is no longer than |v| t_s, so the reach bounds it too.
      const double reach = robot.radius + o.spec.radius + travel_speed * dt + o.travel() + kBroadPhaseMargin;
      if ((o.position - p0).squaredNorm() > reach * reach) {
        o.body->SetAwake(false);
      } else {
        o.body->SetAwake(true);
        o.body->SetLinearVelocity(to_b2((o.target - o.position) / dt));
      }
    }
    if (!motion.arc) robot_body->SetLinearVelocity(to_b2(motion.straight_velocity));

    // Box2D reports a contact in the Step call after the one that moved the
    // bodies into touch (Collide runs before integration). Call c = 1..S
    // therefore reports touching at the end of sub-step c - 1, and a final
    // Step(0) collides the end positions (sub-step S) without integrating.
    // On an arc, each sub-step starts on the exact arc point and moves along
    // the chord to the next one, so the sub-step ends Box2D collides at lie
    // on the arc, not on the step's chord.
    collector.begins.clear();
    Vec2 arc_from = p0;
    for (int c = 1; c <= S; ++c) {
      collector.call = c - 1;
      if (motion.arc) {
        const Vec2 arc_to = c == S ? p1 : motion.position_at(static_cast<double>(c) / S);
        robot_body->SetTransform(to_b2(arc_from), 0.0f);
        robot_body->SetLinearVelocity(to_b2((arc_to - arc_from) / (dt / S)));
        arc_from = arc_to;
      }
      // A crowd member on a path of several pieces: like the arc, each
      // sub-step starts on the exact path point and moves along the chord to
      // the next one.
      if (crowd && crowd->updates_per_step() > 1)
        for (ObstacleSlot& o : obstacles) {
          if (!o.present || !o.path || !o.body->IsAwake()) continue;
          const Vec2 from = o.position_at(static_cast<double>(c - 1) / S);
          const Vec2 to = o.position_at(static_cast<double>(c) / S);
          o.body->SetTransform(to_b2(from), 0.0f);
          o.body->SetLinearVelocity(to_b2((to - from) / (dt / S)));
        }
      world.Step(h, 1, 1);
    }
    // Pin the bodies to the exact double-precision step-end positions.
    robot_body->SetTransform(to_b2(p1), 0.0f);
    for (ObstacleSlot& o : obstacles)
      if (o.present) o.body->SetTransform(to_b2(o.target), 0.0f);
    collector.call = S;
    world.Step(0.0f, 1, 1);

    const bool moving = (motion.arc ? motion.rate.v : a.speed) != 0.0;
    for (const auto& b : collector.begins) {
      ContactEvent c = make_contact(b.other, std::max(b.call, 0), motion, moving);
      c.missed_by_step_end = !step_end_overlap(b.other, p1);
      result.contacts.push_back(c);
    }
    std::stable_sort(result.contacts.begin(), result.contacts.end(),
                     [](const ContactEvent& x, const ContactEvent& y) { return x.substep < y.substep; });

    // Step-end state (the reference's check needs it).
    robot.position = p1;
    if (motion.arc) {
      robot.heading = wrap_angle(robot.heading + motion.rate.omega * dt);
      robot.speed = motion.rate.v;
      robot.turn_rate = motion.rate.omega;
    } else {
      robot.heading = a.heading;
      robot.speed = a.speed;
    }

    // The reference's step-end check, in its order. Its world has already
    // moved the obstacles and removed those that finished (move, remove,
    // check: §1-§2), so a leaving obstacle is not checked (step_end_overlap).
    const bool at_goal = goal_reached(problem.reward, p1, problem.goal);
    std::optional<std::uintptr_t> overlap_obstacle, overlap_wall;
    for (std::size_t i = 0; i < obstacles.size() && !overlap_obstacle; ++i)
      if (step_end_overlap(obstacle_tag(i), p1)) overlap_obstacle = obstacle_tag(i);
    for (std::size_t w = 4; w < problem.walls.size() && !overlap_wall; ++w)
      if (step_end_overlap(wall_tag(w), p1)) overlap_wall = wall_tag(w);
    const bool out = !problem.map.contains_disc(p1, robot.radius);

    if (scenario.episode.collision == CollisionMode::contact && !result.contacts.empty()) {
      result.ending = result.contacts.front();
      result.event = result.ending->border_wall ? StepEvent::out_of_bounds : StepEvent::collision;
    } else if (at_goal) {
      result.event = StepEvent::goal;
    } else if (overlap_obstacle || overlap_wall) {
      result.event = StepEvent::collision;
      result.ending = make_contact(overlap_obstacle ? *overlap_obstacle : *overlap_wall, S, motion, moving);
      const std::uintptr_t tag = overlap_obstacle ? *overlap_obstacle : *overlap_wall;
      if (scenario.episode.collision == CollisionMode::contact && !collector.touching.count(tag))
        result.warnings.push_back("step-end overlap without a Box2D contact");
    } else if (out) {
      result.event = StepEvent::out_of_bounds;
      std::uintptr_t border = wall_tag(0);
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t w = 0; w < 4; ++w) {
        const double d = distance_to_segment(problem.walls[w], p1);
        if (d < nearest) nearest = d, border = wall_tag(w);
      }
      result.ending = make_contact(border, S, motion, moving);
    }

    for (ObstacleSlot& o : obstacles) {
      if (!o.present) continue;
      o.velocity = (o.target - o.position) / dt;
      o.position = o.target;
      if (o.leaving) {
        result.removed.push_back({o.spec.id, o.position, o.spec.radius, o.spec.max_speed, o.velocity});
        o.present = false;
        o.body->SetEnabled(false);
      }
    }
    for (ObstacleSlot& o : obstacles) {
      if (o.present) continue;
      if (const std::optional<Vec2> back = o.behaviour->reenters(step + 1)) {
        o.present = true;
        o.position = *back;
        o.body->SetEnabled(true);
        o.body->SetTransform(to_b2(o.position), 0.0f);
      }
    }
    ++step;
    seen.push_back(current_view());
    const auto keep = static_cast<std::size_t>(scenario.episode.sensing_latency) + 1;
    if (seen.size() > keep) {
      const auto drop = static_cast<long>(seen.size() - keep);
      seen.erase(seen.begin(), seen.begin() + drop);
      seen_first += static_cast<int>(drop);
    }
    return result;
  }
};

namespace {

/// Box2D 2.4 fills its static contact-function table on the first contact it
/// creates, without a lock (b2Contact::Create). Worlds stepped on several
/// threads (sweeps) would race on it, so the first World makes one contact
/// under std::call_once: two overlapping discs, one Step.
void initialise_box2d_statics() {
  static std::once_flag once;
  std::call_once(once, [] {
    b2World w(b2Vec2(0.0f, 0.0f));
    b2CircleShape disc;
    disc.m_radius = 1.0f;
    for (int i = 0; i < 2; ++i) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      w.CreateBody(&def)->CreateFixture(&disc, 1.0f);
    }
    w.Step(0.01f, 1, 1);
  });
}

}  // namespace

World::World(const Scenario& scenario, std::uint64_t seed)
    : impl_((initialise_box2d_statics(), std::make_unique<Impl>(scenario, seed))) {}
World::~World() = default;

const ProblemSpec& World::problem() const { return impl_->problem; }

Snapshot World::snapshot() const {
  Snapshot s;
  s.problem = &impl_->problem;
  s.step = impl_->step;
  s.episode_seed = impl_->seed;
  s.robot = impl_->robot;
  const int lag = impl_->scenario.episode.sensing_latency;
  s.obstacles = impl_->seen[static_cast<std::size_t>(std::max(0, impl_->step - lag) - impl_->seen_first)];
  return s;
}

WorldStepResult World::step(const Action& action) { return impl_->advance(action); }

int World::step_index() const { return impl_->step; }

RobotPose World::robot() const {
  return {impl_->robot.position, impl_->robot.heading, impl_->robot.speed};
}

std::vector<ObstacleState> World::obstacles() const {
  std::vector<ObstacleState> out;
  for (const auto& o : impl_->obstacles)
    if (o.present) out.push_back({o.spec.id, o.position, o.spec.radius, o.spec.max_speed, o.velocity});
  return out;
}

std::vector<ObstacleState> World::obstacles_within_last_step(double f) const {
  std::vector<ObstacleState> out;
  for (const auto& o : impl_->obstacles)
    if (o.present)
      out.push_back({o.spec.id, impl_->step == 0 ? o.position : o.position_at(f), o.spec.radius, o.spec.max_speed,
                     o.velocity});
  return out;
}

const std::vector<ObstacleSpec>& World::resolved_obstacles() const { return impl_->resolved; }

WorldInfo World::info() const {
  WorldInfo w;
  w.map = impl_->problem.map;
  w.walls = impl_->problem.walls;
  w.border_wall_count = 4;
  w.goal = impl_->problem.goal;
  w.goal_tolerance = impl_->problem.reward.goal_tolerance;
  w.robot_radius = impl_->robot.radius;
  w.dt = impl_->problem.dt;
  w.substeps = impl_->scenario.episode.substeps;
  return w;
}

double World::clearance() const {
  const Vec2 p = impl_->robot.position;
  const double r = impl_->robot.radius;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : impl_->obstacles)
    if (o.present) best = std::min(best, (o.position - p).norm() - r - o.spec.radius);
  for (const Segment& w : impl_->problem.walls) best = std::min(best, distance_to_segment(w, p) - r);
  return best;
}

}  // namespace vomcts
