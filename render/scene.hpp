#pragma once
// The episode scene, styled after the paper's Figure 5: dark border walls,
// black obstacle discs, a blue robot disc with a heading tick, a red goal
// cross, the robot's trail, and a text header. Overlays add the planner's
// reasoning for the step (VO arcs, MCTS root actions), the inflated radii of
// Algorithm 1 (Figure 5b), contacts and obstacle trails.
#include <set>
#include <string>

#include "render/draw.hpp"
#include "sim/record.hpp"

namespace vomcts::render {

enum class Overlay {
  vo,        ///< safe (green) and forbidden (red) arcs of the step's VO headings, forward and backward
  tree,      ///< MCTS root actions as rays from the robot's edge, |v| t_s long, coloured by Q
  radii,     ///< r1 = v_max t_s around the robot, r2 = r_i + r_R + v_max,i t_s around obstacles
  trails,    ///< recent obstacle positions
  contacts,  ///< contact points of the last step and the body touched
};

/// The scene's colours (exact: frames contain nothing else but the Q ramp).
namespace palette {
inline constexpr Color background{255, 255, 255};
inline constexpr Color wall{48, 48, 48};
inline constexpr Color obstacle{0, 0, 0};
inline constexpr Color robot{30, 90, 220};
inline constexpr Color robot_tick{255, 255, 255};
inline constexpr Color robot_trail{130, 165, 235};
inline constexpr Color goal{220, 30, 30};
inline constexpr Color obstacle_trail{175, 175, 175};
inline constexpr Color r2_fill{255, 244, 196};
inline constexpr Color r2_edge{225, 185, 40};
inline constexpr Color r1_edge{90, 190, 255};
inline constexpr Color vo_safe{40, 170, 70};
inline constexpr Color vo_forbidden{225, 45, 45};
inline constexpr Color contact{235, 0, 200};
inline constexpr Color collided{255, 140, 0};
inline constexpr Color header_background{236, 236, 236};
inline constexpr Color header_text{20, 20, 20};
}  // namespace palette

/// Colour of a Q value at `t` in [0, 1] (0 = worst root action of the step,
/// 1 = best), from 16 fixed levels so GIF palettes stay exact.
Color q_color(double t);

/// What the scene needs beyond the record.
struct SceneOptions {
  std::set<Overlay> overlays;
  int header_px = 44;            ///< rows of text at the top
  int margin_px = 12;            ///< around the map
  int obstacle_trail_steps = 15; ///< trail length with the trails overlay (steps)
  double robot_max_speed = 0.3;  ///< m/s, v_max, for r1 and the forward VO arc (§5)
  double robot_backward_speed = 0.1;  ///< m/s, |v_min|, for the backward VO arc (§5)
  double robot_max_turn_rate = 1.9;   ///< rad/s, omega_max: the VO arcs span the turning window
};

/// Frames of an episode: one per step (the state at its start, with that
/// step's planner overlays) plus the final state.
inline int frame_count(const EpisodeRecord& record) {
  return static_cast<int>(record.steps.size()) + 1;
}

/// The view a scene uses for `record` on a `width` x `height` image.
View scene_view(const EpisodeRecord& record, int width_px, int height_px,
                const SceneOptions& options);

/// Draws frame `frame` (0 .. frame_count - 1) of `record` onto `draw`,
/// setting its view first.
void draw_scene(const EpisodeRecord& record, int frame, const SceneOptions& options, Draw& draw);

}  // namespace vomcts::render
