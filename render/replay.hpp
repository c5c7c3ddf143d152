#pragma once
// Replays of episode records: GIF per episode, PNG per frame, PNG of the
// initial state. What `vomcts run --gif`, `vomcts replay` and `vomcts render`
// call. Every file is written whole or not at all (temporary file, rename).
#include <memory>
#include <set>
#include <string>

#include "render/image.hpp"
#include "render/scene.hpp"
#include "sim/atomic_file.hpp"
#include "sim/episode.hpp"
#include "sim/record.hpp"

namespace vomcts::render {

struct RenderOptions {
  int width = 640;                ///< px
  int height = 640;               ///< px
  std::set<Overlay> overlays;     ///< none by default
  int frame_delay_cs = 10;        ///< GIF: each step's frame, 1/100 s
  int final_hold_cs = 200;        ///< GIF: the final frame, 1/100 s
  int obstacle_trail_steps = 15;  ///< steps of trail with the trails overlay
  /// Anti-aliasing as a supersampling factor per axis, 1..4: the scene is
  /// drawn at that many times the size and each antialias x antialias block
  /// averaged into one pixel. 1 (the default) is off: every pixel is one of
  /// the colours drawn and GIF palettes stay exact.
  int antialias = 1;
  /// false: no text header (the map fills the frame; small frames for RL, down to 64 px).
  bool header = true;
};

/// Parses "vo,tree,radii,trails,contacts" (any subset, any order; "all";
/// "none" or "" for no overlay). Throws vomcts::Error naming a bad item.
std::set<Overlay> parse_overlays(const std::string& csv);
const char* to_string(Overlay overlay);

/// Renders frames of records; keeps one OSMesa context for all of them.
class ReplayRenderer {
 public:
  /// Throws vomcts::Error on bad options or when OSMesa cannot start.
  explicit ReplayRenderer(const RenderOptions& options);
  ~ReplayRenderer();
  ReplayRenderer(const ReplayRenderer&) = delete;
  ReplayRenderer& operator=(const ReplayRenderer&) = delete;

  /// Frame `frame` of `record` (0 .. frame_count(record) - 1): the state at
  /// the start of that step with the step's planner overlays; the last frame
  /// is the end state. The reference stays valid until the next call (the
  /// renderer reuses one buffer: a fresh 1.2 MB image per frame cost a fifth
  /// of the frame time in page faults).
  const Image& frame(const EpisodeRecord& record, int frame);
  const RenderOptions& options() const { return options_; }

 private:
  RenderOptions options_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The frames of one episode, drawn as its steps come in (what `vomcts run`
/// does while the episode runs) or all at once from a finished record, kept
/// in memory (the GIF encoded, each PNG frame encoded), and written only by
/// write(): every file or none.
///
/// Frame k needs step k (its planner overlays), and the scene draws frame k
/// from steps 0..k only, so frames drawn while the episode runs are the
/// frames of the finished record, byte for byte.
class EpisodeFrames {
 public:
  /// Keeps the GIF with `gif`, the PNG frames with `pngs`. Throws
  /// vomcts::Error on bad options or when OSMesa cannot start, before
  /// anything is drawn.
  EpisodeFrames(const RenderOptions& options, bool gif, bool pngs);
  ~EpisodeFrames();
  EpisodeFrames(const EpisodeFrames&) = delete;
  EpisodeFrames& operator=(const EpisodeFrames&) = delete;

  /// Draws every frame `record`'s steps allow that is not drawn yet (frame k
  /// once step k is there). `record` must be the same episode each call.
  void update(const EpisodeRecord& record);
  /// A RunOptions::on_step observer calling update() after each step. The
  /// frames need the steps: it throws vomcts::Error when the episode runs
  /// with keep_steps false.
  StepObserver observer();
  /// Draws the frames still missing and the final frame: the episode is over.
  void finish(const EpisodeRecord& record);

  int frames_drawn() const;
  /// The whole GIF (after finish(), when kept).
  const std::string& gif() const;
  /// Writes the GIF to `gif_path` and the PNG frames into `frames_dir`
  /// (created when missing) for the non-empty ones; after finish(). When a
  /// write fails, removes the files (and folders) this call wrote, then
  /// throws vomcts::Error naming the path.
  void write(const std::string& gif_path, const std::string& frames_dir) const;
  /// The same files staged into `out` (written when the caller commits it,
  /// together with its other outputs).
  void stage(OutputSet& out, const std::string& gif_path, const std::string& frames_dir) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The episode as an animated GIF (one frame per step plus the end state,
/// looping forever, the last frame held for final_hold_cs).
std::string episode_gif(const EpisodeRecord& record, const RenderOptions& options);
void write_episode_gif(const EpisodeRecord& record, const RenderOptions& options,
                       const std::string& gif_path);
/// Every frame as DIR/frame_00000.png, ... (DIR is created when missing).
void write_episode_frames(const EpisodeRecord& record, const RenderOptions& options,
                          const std::string& dir);
/// Renders each frame once and writes the GIF (when `gif_path` is not empty)
/// and the PNG frames (when `frames_dir` is not empty), all after the last
/// frame is drawn, so a failure leaves none of them (EpisodeFrames::write).
void write_episode_outputs(const EpisodeRecord& record, const RenderOptions& options,
                           const std::string& gif_path, const std::string& frames_dir);
/// Frame 0 (the initial state) as a PNG.
void write_initial_png(const EpisodeRecord& record, const RenderOptions& options,
                       const std::string& png_path);

/// The file name of frame `frame` inside a frames folder: "frame_00012.png".
std::string frame_file_name(int frame);

}  // namespace vomcts::render
