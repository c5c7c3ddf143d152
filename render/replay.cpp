#include "render/replay.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "render/gif.hpp"
#include "render/osmesa_canvas.hpp"
#include "render/png.hpp"
#include "sim/atomic_file.hpp"

namespace vomcts::render {

namespace {
constexpr Overlay kAllOverlays[] = {Overlay::vo, Overlay::tree, Overlay::radii, Overlay::trails,
                                    Overlay::contacts};
}

const char* to_string(Overlay overlay) {
  switch (overlay) {
    case Overlay::vo: return "vo";
    case Overlay::tree: return "tree";
    case Overlay::radii: return "radii";
    case Overlay::trails: return "trails";
    case Overlay::contacts: return "contacts";
  }
  return "?";
}

std::set<Overlay> parse_overlays(const std::string& csv) {
  std::set<Overlay> out;
  std::stringstream in(csv);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    item = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (item.empty() || item == "none") continue;
    if (item == "all") {
      out.insert(std::begin(kAllOverlays), std::end(kAllOverlays));
      continue;
    }
    bool known = false;
    for (Overlay o : kAllOverlays)
      if (item == to_string(o)) {
        out.insert(o);
        known = true;
      }
    VOMCTS_CHECK(known, "--overlay: unknown overlay '", item,
                 "' (expected a comma-separated list of vo, tree, radii, trails, contacts, all, "
                 "none)");
  }
  return out;
}

namespace {

void check_options(const RenderOptions& o) {
  VOMCTS_CHECK(o.width >= 64 && o.width <= 8192 && o.height >= 64 && o.height <= 8192,
               "render: image size ", o.width, "x", o.height, " outside 64..8192 px");
  VOMCTS_CHECK(o.frame_delay_cs >= 0 && o.frame_delay_cs <= 65535, "render: frame delay ",
               o.frame_delay_cs, " cs outside 0..65535");
  VOMCTS_CHECK(o.final_hold_cs >= 0 && o.final_hold_cs <= 65535, "render: final hold ",
               o.final_hold_cs, " cs outside 0..65535");
  VOMCTS_CHECK(o.obstacle_trail_steps >= 0, "render: obstacle trail length ",
               o.obstacle_trail_steps, " < 0");
  VOMCTS_CHECK(o.antialias >= 1 && o.antialias <= 4, "render: --antialias ", o.antialias,
               " outside 1..4");
  VOMCTS_CHECK(o.width * o.antialias <= 8192 && o.height * o.antialias <= 8192,
               "render: --antialias ", o.antialias, " at ", o.width, "x", o.height,
               " px needs a ", o.width * o.antialias, "x", o.height * o.antialias,
               " px buffer, over the 8192 px limit");
}

/// A number in the record's resolved scenario at `path`, when it is there.
void scenario_number(const nlohmann::json& scenario, std::initializer_list<const char*> path,
                     double& value) {
  const nlohmann::json* j = &scenario;
  for (const char* key : path) {
    if (!j->is_object() || !j->contains(key)) return;
    j = &(*j)[key];
  }
  if (j->is_number()) value = j->get<double>();
}

SceneOptions scene_options(const EpisodeRecord& record, const RenderOptions& o) {
  SceneOptions s;
  s.overlays = o.overlays;
  s.obstacle_trail_steps = o.obstacle_trail_steps;
  if (!o.header) s.header_px = 0;
  // The robot's limits are not in the record's world block; the resolved
  // scenario carries them. Without them the paper's values stand (§3, §5).
  scenario_number(record.scenario, {"robot", "max_speed"}, s.robot_max_speed);
  double min_speed = -s.robot_backward_speed;
  scenario_number(record.scenario, {"robot", "min_speed"}, min_speed);
  s.robot_backward_speed = std::abs(min_speed);
  scenario_number(record.scenario, {"robot", "max_turn_rate"}, s.robot_max_turn_rate);
  return s;
}

}  // namespace

struct ReplayRenderer::Impl {
  OsmesaCanvas canvas;
  Image image;
  explicit Impl(const RenderOptions& o) : canvas(o.width, o.height, o.antialias) {}
};

ReplayRenderer::ReplayRenderer(const RenderOptions& options) : options_(options) {
  check_options(options_);
  impl_ = std::make_unique<Impl>(options_);
}

ReplayRenderer::~ReplayRenderer() = default;

const Image& ReplayRenderer::frame(const EpisodeRecord& record, int frame) {
  draw_scene(record, frame, scene_options(record, options_), impl_->canvas);
  impl_->canvas.read(impl_->image);
  return impl_->image;
}

std::string frame_file_name(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%05d.png", frame);
  return buf;
}

struct EpisodeFrames::Impl {
  ReplayRenderer renderer;
  std::optional<GifEncoder> gif;
  bool keep_pngs = false;
  std::vector<std::string> pngs;  ///< encoded frames, in order
  std::string gif_bytes;
  int drawn = 0;
  bool finished = false;

  Impl(const RenderOptions& options, bool want_gif, bool want_pngs)
      : renderer(options), keep_pngs(want_pngs) {
    if (want_gif) gif.emplace(options.width, options.height);
  }

  void draw(const EpisodeRecord& record, int k, bool final) {
    const Image& image = renderer.frame(record, k);
    const RenderOptions& o = renderer.options();
    if (gif) gif->add_frame(image, final ? o.final_hold_cs : o.frame_delay_cs);
    if (keep_pngs) pngs.push_back(encode_png(image));
    ++drawn;
  }
};

EpisodeFrames::EpisodeFrames(const RenderOptions& options, bool gif, bool pngs)
    : impl_(std::make_unique<Impl>(options, gif, pngs)) {}

EpisodeFrames::~EpisodeFrames() = default;

void EpisodeFrames::update(const EpisodeRecord& record) {
  VOMCTS_CHECK(!impl_->finished, "render: frames added after the final frame");
  // Frame k shows step k's decision, so it waits for step k.
  const int ready = static_cast<int>(record.steps.size());
  while (impl_->drawn < ready) impl_->draw(record, impl_->drawn, false);
}

StepObserver EpisodeFrames::observer() {
  return [this](const EpisodeRecord& record, const StepRecord* step) {
    if (!step) return;
    VOMCTS_CHECK(!record.steps.empty() && &record.steps.back() == step,
                 "render: drawing an episode as it runs needs its steps (RunOptions::keep_steps)");
    update(record);
  };
}

void EpisodeFrames::finish(const EpisodeRecord& record) {
  update(record);
  VOMCTS_CHECK(impl_->drawn == frame_count(record) - 1,
               "render: the record has fewer steps than the frames drawn");
  impl_->draw(record, impl_->drawn, true);
  impl_->finished = true;
  if (impl_->gif) impl_->gif_bytes = impl_->gif->finish();
}

int EpisodeFrames::frames_drawn() const { return impl_->drawn; }

const std::string& EpisodeFrames::gif() const {
  VOMCTS_CHECK(impl_->finished && impl_->gif, "render: no finished GIF");
  return impl_->gif_bytes;
}

void EpisodeFrames::stage(OutputSet& out, const std::string& gif_path,
                          const std::string& frames_dir) const {
  namespace fs = std::filesystem;
  VOMCTS_CHECK(impl_->finished, "render: write() before finish()");
  if (!frames_dir.empty()) {
    VOMCTS_CHECK(impl_->keep_pngs, "render: the PNG frames were not kept");
    out.make_folder(frames_dir);
    for (std::size_t k = 0; k < impl_->pngs.size(); ++k)
      out.stage((fs::path(frames_dir) / frame_file_name(static_cast<int>(k))).string(), impl_->pngs[k]);
    // The folder then holds this episode's frames 0..n-1; a longer episode
    // written there before left frames n, n+1, ... that would read as ours.
    std::error_code ec;
    for (int k = static_cast<int>(impl_->pngs.size());; ++k) {
      const fs::path stale = fs::path(frames_dir) / frame_file_name(k);
      if (!fs::is_regular_file(stale, ec)) break;
      out.remove_on_commit(stale.string());
    }
  }
  if (!gif_path.empty()) out.stage(gif_path, gif());
}

void EpisodeFrames::write(const std::string& gif_path, const std::string& frames_dir) const {
  OutputSet out;
  stage(out, gif_path, frames_dir);
  out.commit();
}

std::string episode_gif(const EpisodeRecord& record, const RenderOptions& options) {
  EpisodeFrames frames(options, true, false);
  frames.finish(record);
  return frames.gif();
}

void write_episode_gif(const EpisodeRecord& record, const RenderOptions& options,
                       const std::string& gif_path) {
  write_episode_outputs(record, options, gif_path, "");
}

void write_episode_frames(const EpisodeRecord& record, const RenderOptions& options,
                          const std::string& dir) {
  write_episode_outputs(record, options, "", dir);
}

void write_episode_outputs(const EpisodeRecord& record, const RenderOptions& options,
                           const std::string& gif_path, const std::string& frames_dir) {
  EpisodeFrames frames(options, !gif_path.empty(), !frames_dir.empty());
  frames.finish(record);
  frames.write(gif_path, frames_dir);
}

void write_initial_png(const EpisodeRecord& record, const RenderOptions& options,
                       const std::string& png_path) {
  ReplayRenderer renderer(options);
  write_png(renderer.frame(record, 0), png_path);
}

}  // namespace vomcts::render
