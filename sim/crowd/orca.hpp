#pragma once
// Optimal Reciprocal Collision Avoidance (van den Berg, Guy, Lin, Manocha,
// "Reciprocal n-body collision avoidance", ISRR 2011), written from the paper.
// Every agent's new velocity is computed from the same state; none is applied
// here. Walls are line segments; each near wall adds one half-plane that keeps
// the agent's disc off it for the obstacle time horizon (see orca.cpp).
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "sim/crowd/neighbour_grid.hpp"

namespace vomcts {

/// One body in the crowd as ORCA sees it: reacting agents and everything they avoid.
struct CrowdBody {
  Vec2 position = Vec2::Zero();  ///< m
  Vec2 velocity = Vec2::Zero();  ///< m/s, current
  double radius = 0.3;           ///< m
  /// Share of a pairwise avoidance this body takes when another agent avoids
  /// it: 0.5 for an ORCA agent (reciprocal), the robot's robot_responsibility,
  /// 0 for a body that does not react to others.
  double responsibility = 0.0;
  bool is_robot = false;
};

/// An ORCA agent's settings (RVO2's names, SI units).
struct OrcaSettings {
  double neighbor_distance = 3.0;  ///< m, centre distance within which others count
  int max_neighbors = 10;
  double time_horizon = 2.0;       ///< s, against other bodies
  double time_horizon_obst = 2.0;  ///< s, against walls (never below dt)
  double max_speed = 1.3;          ///< m/s, the LP's speed disc
  bool sees_robot = true;
  double robot_responsibility = 0.5;  ///< share of the avoidance assumed taken by the robot
  /// m added to the agent's radius when it avoids: ORCA's answers lie on the
  /// boundary of what is collision-free, so agents re-planning each step end
  /// up grazing each other; a margin keeps grazes from being contacts.
  double safety_margin = 0.05;
};

/// A half-plane n . v <= offset in velocity space (n unit).
struct HalfPlane {
  Vec2 normal = Vec2::UnitX();
  double offset = 0.0;
};

/// Reusable buffers of one ORCA solver (no allocation per agent after warm-up).
class Orca {
 public:
  /// New velocities for `agents` (indices into `bodies`), from the same state.
  /// `grid` indexes the bodies' positions; `dt` is the update period (s).
  void velocities(const std::vector<CrowdBody>& bodies, const std::vector<std::uint32_t>& agents,
                  const std::vector<OrcaSettings>& settings, const std::vector<Vec2>& preferred,
                  const std::vector<Segment>& walls, const NeighbourGrid& grid, double dt,
                  std::vector<Vec2>& out);

  /// The velocity nearest `preferred` with |v| <= max_speed in all half-planes;
  /// the first `hard` planes (walls) are kept when they and the others cannot
  /// all hold, and the largest violation of the rest is minimised (the paper's
  /// 3-D linear program). Exposed for tests.
  static Vec2 solve(const std::vector<HalfPlane>& planes, std::size_t hard, double max_speed,
                    const Vec2& preferred);

 private:
  std::vector<NeighbourGrid::Hit> hits_;
  std::vector<HalfPlane> planes_;
  std::vector<HalfPlane> projected_;  ///< the 3-D program's planes
};

/// The ORCA half-plane that agent `a` gets from body `b` (`share`: the part
/// of the avoidance `a` takes). Exposed for tests.
HalfPlane orca_half_plane(const CrowdBody& a, const CrowdBody& b, double share, double time_horizon,
                          double dt);

}  // namespace vomcts
