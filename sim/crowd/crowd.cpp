#include "sim/crowd/crowd.hpp"

#include <algorithm>
#include <cmath>

#include "sim/behaviours.hpp"
#include "sim/scenario.hpp"

namespace vomcts {

struct Crowd::Member {
  std::size_t slot = 0;
  bool orca = true;  ///< else social force
  CrowdSpec spec;
  double radius = 0.3;
  double max_speed = 1.3;
  double preferred_speed = 1.3;
  Vec2 velocity = Vec2::Zero();
  Vec2 goal = Vec2::Zero();
  std::size_t next_waypoint = 0;
  Rng rng;
  std::size_t index = 0;  ///< in members_
  /// Where its path starts in paths_.
  std::size_t slot_path(int updates) const { return index * static_cast<std::size_t>(updates + 1); }
};

class CrowdMemberBehaviour final : public ObstacleBehaviour {
 public:
  CrowdMemberBehaviour(std::shared_ptr<Crowd> crowd, std::size_t slot)
      : crowd_(std::move(crowd)), slot_(slot) {}
  std::optional<Vec2> next(int, const Vec2&) override { return crowd_->target_[slot_]; }

 private:
  std::shared_ptr<Crowd> crowd_;
  std::size_t slot_;
};

std::shared_ptr<Crowd> Crowd::make(const std::vector<ObstacleSpec>& obstacles, const Bounds& map,
                                   const std::vector<Segment>& walls, double dt, double update_period,
                                   std::uint64_t episode_seed) {
  const bool any = std::any_of(obstacles.begin(), obstacles.end(), [](const ObstacleSpec& o) {
    return o.behaviour.type == BehaviourType::orca || o.behaviour.type == BehaviourType::social_force;
  });
  if (!any) return nullptr;
  std::shared_ptr<Crowd> c(new Crowd());
  c->map_ = map;
  c->walls_ = walls;
  c->dt_ = dt;
  c->updates_ = static_cast<int>(crowd_updates_per_step(dt, update_period));
  c->h_ = dt / c->updates_;
  c->member_of_.assign(obstacles.size(), -1);
  c->radius_.resize(obstacles.size());
  c->last_position_.resize(obstacles.size());
  c->last_present_.assign(obstacles.size(), 0);
  c->target_.resize(obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleSpec& o = obstacles[i];
    c->radius_[i] = o.radius;
    c->last_position_[i] = o.position;
    c->target_[i] = o.position;
    const BehaviourType t = o.behaviour.type;
    if (t != BehaviourType::orca && t != BehaviourType::social_force) continue;
    Member m;
    m.slot = i;
    m.orca = t == BehaviourType::orca;
    m.spec = o.behaviour.crowd;
    m.radius = o.radius;
    m.max_speed = o.max_speed;
    m.preferred_speed = m.spec.preferred_speed > 0.0 ? std::min(m.spec.preferred_speed, o.max_speed)
                                                     : o.max_speed;
    m.rng = Rng(derive_seed(episode_seed, "crowd_goal", static_cast<std::uint64_t>(o.id)));
    if (m.spec.goal) m.goal = *m.spec.goal;
    else if (m.spec.goal_rule == GoalRule::random) m.goal = c->random_free_point(m.rng, o.radius);
    else if (m.spec.goal_rule == GoalRule::waypoints && !m.spec.waypoints.empty())
      m.goal = m.spec.waypoints[m.next_waypoint++ % m.spec.waypoints.size()];
    else m.goal = o.position;
    m.index = c->members_.size();
    c->member_of_[i] = static_cast<int>(c->members_.size());
    c->cell_size_ = std::max(c->cell_size_, m.spec.neighbor_distance);
    c->members_.push_back(std::move(m));
  }
  c->paths_.resize(c->members_.size() * static_cast<std::size_t>(c->updates_ + 1));
  for (const Member& m : c->members_)
    for (int k = 0; k <= c->updates_; ++k) c->paths_[m.slot_path(c->updates_) + k] = obstacles[m.slot].position;
  return c;
}

const Vec2* Crowd::path(std::size_t slot) const {
  const Member& m = members_.at(static_cast<std::size_t>(member_of_.at(slot)));
  return &paths_[m.slot_path(updates_)];
}

bool Crowd::is_member(std::size_t slot) const { return member_of_.at(slot) >= 0; }

std::unique_ptr<ObstacleBehaviour> Crowd::member(std::size_t slot) {
  return std::make_unique<CrowdMemberBehaviour>(shared_from_this(), slot);
}

Vec2 Crowd::random_free_point(Rng& rng, double radius) const {
  // Goal bounds: the map inset by the agent's radius, and not within it of a wall.
  const Vec2 lo = map_.min + Vec2::Constant(radius), hi = map_.max - Vec2::Constant(radius);
  Vec2 p = 0.5 * (map_.min + map_.max);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    p = Vec2(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    bool free = true;
    for (std::size_t w = 4; w < walls_.size() && free; ++w)
      free = distance_to_segment(walls_[w], p) > radius;
    if (free) break;
  }
  return p;
}

void Crowd::refresh_goal(Member& m, const Vec2& position) {
  if ((m.goal - position).norm() > m.spec.goal_radius) return;
  switch (m.spec.goal_rule) {
    case GoalRule::fixed: break;
    case GoalRule::random: m.goal = random_free_point(m.rng, m.radius); break;
    case GoalRule::waypoints:
      if (!m.spec.waypoints.empty())
        m.goal = m.spec.waypoints[m.next_waypoint++ % m.spec.waypoints.size()];
      break;
  }
}

void Crowd::update(const CrowdInput& in) {
  current_ = *in.positions;
  for (int k = 0; k < updates_; ++k) update_once(in, k);
  for (const Member& m : members_) target_[m.slot] = current_[m.slot];
  last_position_ = *in.positions;
  last_present_ = *in.present;
}

void Crowd::update_once(const CrowdInput& in, int k) {
  const std::vector<Vec2>& start = *in.positions;
  const std::vector<char>& present = *in.present;
  const double f = static_cast<double>(k) / updates_;
  bodies_.clear();
  body_positions_.clear();
  orca_agents_.clear(), sf_agents_.clear(), orca_members_.clear(), sf_members_.clear();
  orca_settings_.clear(), sf_settings_.clear(), orca_preferred_.clear(), sf_preferred_.clear();
  for (std::size_t i = 0; i < start.size(); ++i) {
    const int mi = member_of_[i];
    // After the first update, an obstacle leaving the world this step is gone.
    if (!present[i] || (k > 0 && mi < 0 && !(*in.moving)[i])) continue;
    CrowdBody b;
    b.position = mi >= 0 || k == 0 ? current_[i] : Vec2(start[i] + f * ((*in.targets)[i] - start[i]));
    b.radius = radius_[i];
    if (mi >= 0) {
      Member& m = members_[static_cast<std::size_t>(mi)];
      b.velocity = m.velocity;
      b.responsibility = m.orca ? 0.5 : 0.0;  // social-force agents do not reciprocate ORCA
      refresh_goal(m, b.position);
      // Preferred velocity: towards the goal, slowing so as to stop on it
      // (ORCA within one update; social force within its relaxation, which
      // lags the velocity by tau: dist / (4 tau) damps the approach critically).
      const Vec2 to_goal = m.goal - b.position;
      const double dist = to_goal.norm();
      const double stop = m.orca ? dist / h_ : dist / (4.0 * m.spec.relaxation_time);
      const Vec2 preferred = dist > 1e-12 ? Vec2(to_goal / dist * std::min(m.preferred_speed, stop))
                                          : Vec2(Vec2::Zero());
      const auto index = static_cast<std::uint32_t>(bodies_.size());
      if (m.orca) {
        orca_agents_.push_back(index);
        orca_members_.push_back(static_cast<std::size_t>(mi));
        OrcaSettings s;
        s.neighbor_distance = m.spec.neighbor_distance;
        s.max_neighbors = m.spec.max_neighbors;
        s.time_horizon = m.spec.time_horizon;
        s.time_horizon_obst = m.spec.time_horizon_obst;
        s.max_speed = m.max_speed;
        s.sees_robot = m.spec.sees_robot;
        s.robot_responsibility = m.spec.robot_responsibility;
        s.safety_margin = m.spec.safety_margin;
        orca_settings_.push_back(s);
        orca_preferred_.push_back(preferred);
      } else {
        sf_agents_.push_back(index);
        sf_members_.push_back(static_cast<std::size_t>(mi));
        SocialForceSettings s;
        s.relaxation_time = m.spec.relaxation_time;
        s.interaction_strength = m.spec.interaction_strength;
        s.interaction_range = m.spec.interaction_range;
        s.neighbor_distance = m.spec.neighbor_distance;
        s.max_speed = m.max_speed;
        s.sees_robot = m.spec.sees_robot;
        sf_settings_.push_back(s);
        sf_preferred_.push_back(preferred);
      }
    } else if (k == 0) {
      b.velocity = last_present_[i] ? Vec2((start[i] - last_position_[i]) / dt_) : Vec2(Vec2::Zero());
    } else {
      b.velocity = ((*in.targets)[i] - start[i]) / dt_;
    }
    bodies_.push_back(b);
    body_positions_.push_back(b.position);
  }
  const std::vector<Vec2>& robot_path = *in.robot_path;
  CrowdBody robot;
  robot.position = robot_path[static_cast<std::size_t>(k)];
  robot.velocity = k == 0 ? in.robot_velocity
                          : Vec2((robot_path[static_cast<std::size_t>(k)] - robot_path[static_cast<std::size_t>(k) - 1]) / h_);
  robot.radius = in.robot_radius;
  robot.is_robot = true;
  bodies_.push_back(robot);
  body_positions_.push_back(robot.position);

  grid_.build(body_positions_, cell_size_);
  orca_.velocities(bodies_, orca_agents_, orca_settings_, orca_preferred_, walls_, grid_, h_,
                   new_velocity_);
  social_force_advance(bodies_, sf_agents_, sf_settings_, sf_preferred_, walls_, grid_, h_,
                       sf_position_, sf_velocity_);
  const auto step_to = [&](const Member& m, const Vec2& p) {
    current_[m.slot] = p;
    Vec2* path = &paths_[m.slot_path(updates_)];
    if (k == 0) path[0] = start[m.slot];
    path[k + 1] = p;
  };
  for (std::size_t a = 0; a < orca_agents_.size(); ++a) {
    Member& m = members_[orca_members_[a]];
    m.velocity = new_velocity_[a];
    step_to(m, map_.clamp(bodies_[orca_agents_[a]].position + h_ * m.velocity));
  }
  for (std::size_t a = 0; a < sf_agents_.size(); ++a) {
    Member& m = members_[sf_members_[a]];
    m.velocity = sf_velocity_[a];
    step_to(m, map_.clamp(sf_position_[a]));
  }
}

}  // namespace vomcts
