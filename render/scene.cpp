#include "render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "core/error.hpp"

namespace vomcts::render {

Color q_color(double t) {
  constexpr int kLevels = 16;
  const int level = static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * (kLevels - 1)));
  // Red -> amber -> green in two linear halves, on integer levels only.
  const Color lo{220, 40, 40}, mid{235, 190, 30}, hi{40, 170, 70};
  const int half = (kLevels - 1) / 2;  // 7: levels 0..7 and 7..15
  const auto mix = [](Color a, Color b, int i, int n) {
    const auto ch = [&](int x, int y) { return static_cast<std::uint8_t>(x + (y - x) * i / n); };
    return Color{ch(a.r, b.r), ch(a.g, b.g), ch(a.b, b.b)};
  };
  return level <= half ? mix(lo, mid, level, half) : mix(mid, hi, level - half, kLevels - 1 - half);
}

namespace {

/// The state a frame shows and the records around it.
struct Frame {
  int index = 0;
  bool final = false;             ///< the end state, after the last step
  double time = 0.0;              ///< s
  const RobotPose* robot = nullptr;
  const std::vector<ObstacleState>* obstacles = nullptr;
  const StepRecord* plan = nullptr;  ///< the step decided in this state (null in the final frame)
  const StepRecord* last = nullptr;  ///< the step that led to this state (null in frame 0)
};

const std::vector<ObstacleState>& obstacles_at(const EpisodeRecord& r, int frame) {
  return frame == 0 ? r.initial_obstacles : r.steps[static_cast<std::size_t>(frame) - 1].obstacles;
}

const RobotPose& robot_at(const EpisodeRecord& r, int frame) {
  return frame == 0 ? r.initial_robot : r.steps[static_cast<std::size_t>(frame) - 1].robot;
}

Frame frame_of(const EpisodeRecord& r, int k) {
  const int n = static_cast<int>(r.steps.size());
  VOMCTS_CHECK(k >= 0 && k <= n, "render: frame ", k, " outside 0..", n);
  Frame f;
  f.index = k;
  f.final = k == n;
  f.robot = &robot_at(r, k);
  f.obstacles = &obstacles_at(r, k);
  if (k < n) f.plan = &r.steps[static_cast<std::size_t>(k)];
  if (k > 0) f.last = &r.steps[static_cast<std::size_t>(k) - 1];
  f.time = f.plan ? f.plan->time : (f.last ? f.last->time + r.world.dt : 0.0);
  return f;
}

const ObstacleState* find_obstacle(const std::vector<ObstacleState>& obs, int id) {
  for (const ObstacleState& o : obs)
    if (o.id == id) return &o;
  return nullptr;
}

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

/// The contacts a frame highlights: with the contacts overlay, those begun in
/// the step that led to it; in the final frame, always the one that ended the
/// episode (the header says "collision": the picture shows where).
std::vector<ContactEvent> contacts_of(const EpisodeRecord& r, const Frame& f, bool overlay) {
  std::vector<ContactEvent> out;
  if (overlay && f.last) out = f.last->contacts;
  if (f.final && r.summary.collision) out.push_back(*r.summary.collision);
  return out;
}

/// Lowest and highest Q of the visited root actions (unvisited ones have no
/// estimate); nullopt when none was visited.
std::optional<std::pair<double, double>> q_range(const std::vector<RootActionStat>& actions) {
  std::optional<std::pair<double, double>> out;
  for (const RootActionStat& a : actions) {
    if (a.visits <= 0) continue;
    out = out ? std::pair(std::min(out->first, a.q), std::max(out->second, a.q))
              : std::pair(a.q, a.q);
  }
  return out;
}

class SceneDrawer {
 public:
  SceneDrawer(const EpisodeRecord& r, const Frame& f, const SceneOptions& o, Draw& d)
      : r_(r), f_(f), o_(o), d_(d), contacts_(contacts_of(r, f, on(Overlay::contacts))) {}

  void draw() {
    d_.clear(palette::background);
    if (on(Overlay::radii)) inflated_discs();
    if (on(Overlay::trails)) obstacle_trails();
    robot_trail();
    walls();
    obstacles();
    // The goal over the obstacles: one parked on it must not hide it.
    d_.draw_cross(r_.world.goal, 0.25, px(0.06, 3.0), palette::goal);
    if (on(Overlay::radii)) inflated_edges();
    robot();
    touched_outlines();
    if (on(Overlay::radii))
      d_.draw_circle(f_.robot->position, o_.robot_max_speed * r_.world.dt, 2.0, palette::r1_edge);
    if (on(Overlay::vo) && f_.plan && f_.plan->stats.vo_computed) vo_arcs();
    if (on(Overlay::tree) && f_.plan) root_actions();
    contact_points();
    if (o_.header_px > 0) header();
  }

 private:
  bool on(Overlay o) const { return o_.overlays.count(o) > 0; }
  /// A width of `metres` in pixels, at least `min_px`.
  double px(double metres, double min_px) const {
    return std::max(min_px, std::round(d_.view().to_pixels(metres)));
  }
  bool touched(BodyKind kind, int id) const {
    return std::any_of(contacts_.begin(), contacts_.end(), [&](const ContactEvent& c) {
      return c.kind == kind && c.body_id == id;
    });
  }
  double r2(const ObstacleState& o) const {
    return o.radius + r_.world.robot_radius + o.max_speed * r_.world.dt;
  }

  void inflated_discs() {
    for (const ObstacleState& o : *f_.obstacles) d_.draw_disc(o.position, r2(o), palette::r2_fill);
  }
  void inflated_edges() {
    for (const ObstacleState& o : *f_.obstacles)
      d_.draw_circle(o.position, r2(o), 1.0, palette::r2_edge);
  }

  void obstacle_trails() {
    const int first = std::max(0, f_.index - o_.obstacle_trail_steps);
    std::vector<Vec2> pts;
    for (const ObstacleState& o : *f_.obstacles) {
      pts.clear();
      for (int j = first; j <= f_.index; ++j)
        if (const ObstacleState* s = find_obstacle(obstacles_at(r_, j), o.id))
          pts.push_back(s->position);
      d_.draw_polyline(pts, 2.0, palette::obstacle_trail);
    }
  }

  void robot_trail() {
    std::vector<Vec2> pts;
    pts.reserve(static_cast<std::size_t>(f_.index) + 1);
    for (int j = 0; j <= f_.index; ++j) pts.push_back(robot_at(r_, j).position);
    d_.draw_polyline(pts, 3.0, palette::robot_trail);
  }

  void walls() {
    // An even width puts the edges of a wall on an integer pixel line on pixel
    // boundaries, not on pixel centres, where the rasteriser's tie rule would
    // fill one side and not its mirror image.
    const double w = 2.0 * std::round(px(0.08, 4.0) / 2.0);
    for (std::size_t i = 0; i < r_.world.walls.size(); ++i) {
      const Segment& s = r_.world.walls[i];
      const bool hit = touched(BodyKind::wall, static_cast<int>(i));
      d_.draw_segment(s.a, s.b, w, hit ? palette::collided : palette::wall);
    }
  }

  /// Obstacles removed at the end of the step that led to this frame: gone
  /// from the state, but there until that instant (a contact in their last
  /// move must show what was hit). Empty for records without `removed`.
  const std::vector<ObstacleState>& just_removed() const {
    static const std::vector<ObstacleState> none;
    return f_.last ? f_.last->removed : none;
  }

  void obstacles() {
    for (const ObstacleState& o : *f_.obstacles)
      d_.draw_disc(o.position, o.radius,
                   touched(BodyKind::obstacle, o.id) ? palette::collided : palette::obstacle);
    // An outline, not a disc: the planner of this frame's step no longer sees it.
    for (const ObstacleState& o : just_removed())
      d_.draw_circle(o.position, o.radius, 2.0,
                     touched(BodyKind::obstacle, o.id) ? palette::collided : palette::obstacle);
  }

  /// The outline of a touched obstacle over the robot, so an overlap shows.
  void touched_outlines() {
    for (const std::vector<ObstacleState>* list : {f_.obstacles, &just_removed()})
      for (const ObstacleState& o : *list)
        if (touched(BodyKind::obstacle, o.id))
          d_.draw_circle(o.position, o.radius, 2.0, palette::collided);
  }

  void robot() {
    const RobotPose& p = *f_.robot;
    const double rr = r_.world.robot_radius;
    d_.draw_disc(p.position, rr, palette::robot);
    // The tick starts off-centre so the centre pixel keeps the robot colour.
    const Vec2 u = unit(p.heading);
    d_.draw_segment(p.position + 0.35 * rr * u, p.position + 0.85 * rr * u, 3.0,
                    palette::robot_tick);
  }

  /// Rings of one-step reach around the robot: the turning window red, the VO
  /// safe intervals green. A ring's radius is r_R + |v| t_s, the distance the
  /// robot's leading edge would travel out to, so the rays of the tree overlay
  /// end on it. The intervals are action headings (PlanStats); at the backward
  /// speed the robot moves along heading + pi, so that ring is turned by pi
  /// and shows where the robot would go.
  void vo_arcs() {
    const PlanStats& s = f_.plan->stats;
    const RobotPose& p = *f_.robot;
    const double rr = r_.world.robot_radius;
    const double turn = std::min(kPi, o_.robot_max_turn_rate * r_.world.dt);
    const auto ring = [&](double reach, double turned, const std::vector<AngleInterval>& safe,
                          double width) {
      const double radius = rr + reach * r_.world.dt;
      const double centre = p.heading + turned;
      d_.draw_arc(p.position, radius, centre - turn, centre + turn, width, palette::vo_forbidden);
      for (const AngleInterval& i : safe)
        d_.draw_arc(p.position, radius, i.lo + turned, i.hi + turned, width, palette::vo_safe);
    };
    ring(o_.robot_max_speed, 0.0, s.safe_forward, 5.0);
    ring(o_.robot_backward_speed, kPi, s.safe_backward, 3.0);
  }

  void root_actions() {
    const auto& actions = f_.plan->stats.root_actions;
    if (actions.empty()) return;
    const auto [qmin, qmax] = q_range(actions).value_or(std::pair(0.0, 0.0));
    // Worst first, so the best rays end on top.
    std::vector<const RootActionStat*> order;
    for (const RootActionStat& a : actions) order.push_back(&a);
    std::stable_sort(order.begin(), order.end(), [](const RootActionStat* a, const RootActionStat* b) {
      return (a->visits > 0 ? a->q : -1e300) < (b->visits > 0 ? b->q : -1e300);
    });
    const RobotPose& p = *f_.robot;
    const double rr = r_.world.robot_radius;
    for (const RootActionStat* a : order) {
      const double t = qmax > qmin ? (a->q - qmin) / (qmax - qmin) : 1.0;
      const Color c = a->visits > 0 ? q_color(t) : palette::obstacle_trail;
      const bool chosen = a->action.speed == f_.plan->action.speed &&
                          a->action.heading == f_.plan->action.heading;
      const double dir = a->action.speed >= 0.0 ? a->action.heading : a->action.heading + kPi;
      const Vec2 edge = p.position + rr * unit(dir);
      if (a->action.speed == 0.0) {
        // Turning in place: a dot at the edge, in the new heading.
        d_.draw_disc(edge, 2.5 / d_.view().scale(), c);
      } else {
        const Vec2 end = edge + std::abs(a->action.speed) * r_.world.dt * unit(dir);
        d_.draw_segment(edge, end, chosen ? 4.0 : 2.0, c);
      }
    }
  }

  void contact_points() {
    for (const ContactEvent& c : contacts_) {
      d_.draw_cross(c.point, 0.08, 3.0, palette::contact);
      d_.draw_circle(c.point, 0.12, 2.0, palette::contact);
    }
  }

  void header() {
    const int scale = d_.width() >= 480 ? 2 : 1;
    d_.fill_rect_px(0, 0, d_.width(), o_.header_px, palette::header_background);
    std::string planner = r_.planner.empty() ? "no planner" : r_.planner;
    if (auto it = r_.planner_params.find("simulations"); it != r_.planner_params.end())
      planner += " m=" + it->second;
    const int n = static_cast<int>(r_.steps.size());
    // No "of n": frame k is drawn from steps 0..k only, so `vomcts run` can
    // draw it when step k completes and it is still the replay's frame k.
    std::string line1 = "step " + std::to_string(f_.index) + "  t " + format("%.1f", f_.time) +
                        " s  " + planner;
    std::string line2;
    if (n == 0) {
      // A scenario preview (vomcts render): name it instead of a planner.
      const auto name = r_.scenario.find("name");
      line1 = name != r_.scenario.end() && name->is_string() ? name->get<std::string>()
                                                             : r_.scenario_file;
      line2 = "initial state, seed " + std::to_string(r_.seed) + ", " +
              std::to_string(f_.obstacles->size()) + " obstacles";
    } else if (f_.final) {
      line2 = std::string(to_string(r_.summary.outcome)) + " after " + std::to_string(n) +
              " steps  rho " + format("%.3f", r_.summary.discounted_return);
    } else {
      double sum = 0.0;
      int contacts = 0;
      for (int j = 0; j < f_.index; ++j) {
        sum += r_.steps[static_cast<std::size_t>(j)].reward;
        contacts += static_cast<int>(r_.steps[static_cast<std::size_t>(j)].contacts.size());
      }
      line2 = "running  reward " + (f_.last ? format("%.3f", f_.last->reward) : std::string("-")) +
              "  sum " + format("%.2f", sum);
      if (contacts > 0) line2 += "  contacts " + std::to_string(contacts);
      // The tree overlay's colours are relative: say what red and green mean.
      if (on(Overlay::tree) && f_.plan)
        if (const auto q = q_range(f_.plan->stats.root_actions))
          line2 += "  Q " + format("%.2f", q->first) + ".." + format("%.2f", q->second);
    }
    const double line_h = 9.0 * scale;
    const double top = std::max(2.0, (o_.header_px - 2.0 * line_h) / 2.0);
    // A line too long for the width drops to the small font rather than being cut.
    const auto text = [&](double y, const std::string& line) {
      const int s = Draw::text_width_px(line, scale) + 16 > d_.width() ? 1 : scale;
      d_.draw_text_px(8, y + (scale - s) * 3.0, line, s, palette::header_text);
    };
    text(top, line1);
    text(top + line_h, line2);
  }

  const EpisodeRecord& r_;
  const Frame& f_;
  const SceneOptions& o_;
  Draw& d_;
  std::vector<ContactEvent> contacts_;
};

}  // namespace

View scene_view(const EpisodeRecord& record, int width_px, int height_px,
                const SceneOptions& options) {
  return View(record.world.map, width_px, height_px, options.header_px, options.margin_px);
}

void draw_scene(const EpisodeRecord& record, int frame, const SceneOptions& options, Draw& draw) {
  const Frame f = frame_of(record, frame);
  draw.set_view(scene_view(record, draw.width(), draw.height(), options));
  SceneDrawer(record, f, options, draw).draw();
}

}  // namespace vomcts::render
