#pragma once
// The pedestrian crowd of one episode: every obstacle whose behaviour reacts
// (orca, social_force). Once per macro-step, before any member moves, the
// world hands it the state at the step start (all obstacles present, the robot,
// the walls) and where the others and the robot will be over the step. The
// crowd splits the step into `updates_per_step` equal updates (the fewest that
// keep the update period at or below the scenario's crowd.update_period). At
// each update it computes every member's velocity from that update's one state
// (nothing is applied before all are computed) and moves the members for one
// update period, so each member walks a path of straight pieces through the
// step; its behaviour reports the path's end, and the world moves its body
// along the path sub-step by sub-step. Other obstacles (recorded people, the
// paper's behaviours) are bodies the members avoid, on their straight way
// through the step, with velocities estimated from their last displacement;
// the robot is one too where `sees_robot`, on its commanded motion, moving at
// the velocity of its last displacement (at the step start: its last action).
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "sim/crowd/orca.hpp"
#include "sim/crowd/social_force.hpp"

namespace vomcts {

struct ObstacleSpec;
class ObstacleBehaviour;

/// The state the crowd reads at a macro-step start (slots in resolved order).
struct CrowdInput {
  const std::vector<Vec2>* positions = nullptr;  ///< m, every obstacle slot, at the step start
  const std::vector<char>* present = nullptr;    ///< 1 where the slot is in the world at the step start
  /// m, the step-end positions of the slots that are not members, where
  /// `moving` is 1 (present and staying in the world for this step); the
  /// crowd's later updates see them on the straight way there.
  const std::vector<Vec2>* targets = nullptr;
  const std::vector<char>* moving = nullptr;
  /// m, the robot at fractions k / updates_per_step() of the step, k = 0..updates.
  const std::vector<Vec2>* robot_path = nullptr;
  Vec2 robot_velocity = Vec2::Zero();            ///< m/s, of its last action
  double robot_radius = 0.3;                     ///< m
};

class Crowd : public std::enable_shared_from_this<Crowd> {
 public:
  /// The crowd of `obstacles` (resolved, in slot order), or null when none reacts.
  /// `update_period` (s): the longest time between two crowd updates.
  static std::shared_ptr<Crowd> make(const std::vector<ObstacleSpec>& obstacles, const Bounds& map,
                                     const std::vector<Segment>& walls, double dt, double update_period,
                                     std::uint64_t episode_seed);
  int updates_per_step() const { return updates_; }

  /// True when slot `slot` is a member (its behaviour comes from member()).
  bool is_member(std::size_t slot) const;
  /// The behaviour of member `slot`: reports the positions update() computed.
  std::unique_ptr<ObstacleBehaviour> member(std::size_t slot);
  /// Computes every member's path through the step from `input`.
  void update(const CrowdInput& input);
  /// Member `slot`'s path of the last update(): updates_per_step() + 1 points
  /// (m), from its step-start position to its step-end one.
  const Vec2* path(std::size_t slot) const;

  struct Member;

 private:
  Crowd() = default;
  Vec2 random_free_point(Rng& rng, double radius) const;
  void refresh_goal(Member& m, const Vec2& position);
  /// One update of period h_ from the members' current positions.
  void update_once(const CrowdInput& in, int k);

  Bounds map_;
  std::vector<Segment> walls_;
  double dt_ = 1.0;
  int updates_ = 1;
  double h_ = 1.0;                   ///< s, dt_ / updates_
  std::vector<int> member_of_;       ///< slot -> index into members_, or -1
  std::vector<Member> members_;
  std::vector<double> radius_;       ///< per slot
  std::vector<Vec2> last_position_;  ///< per slot, at the previous update
  std::vector<char> last_present_;
  std::vector<Vec2> target_;         ///< per slot, step-end positions of members
  std::vector<Vec2> paths_;          ///< per member, updates_ + 1 points
  std::vector<Vec2> current_;        ///< per slot, members' positions at the current update
  // Buffers.
  std::vector<CrowdBody> bodies_;
  std::vector<Vec2> body_positions_;
  std::vector<std::uint32_t> orca_agents_, sf_agents_;
  std::vector<std::size_t> orca_members_, sf_members_;
  std::vector<OrcaSettings> orca_settings_;
  std::vector<SocialForceSettings> sf_settings_;
  std::vector<Vec2> orca_preferred_, sf_preferred_, new_velocity_, sf_position_, sf_velocity_;
  NeighbourGrid grid_;
  Orca orca_;
  double cell_size_ = 3.0;

  friend class CrowdMemberBehaviour;
};

}  // namespace vomcts
