#include "render/replay.hpp"

#include <cstdio>
#include <filesystem>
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
  Impl(int w, int h) : canvas(w, h) {}
};

ReplayRenderer::ReplayRenderer(const RenderOptions& options) : options_(options) {
  check_options(options_);
  impl_ = std::make_unique<Impl>(options_.width, options_.height);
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

namespace {

/// Renders every frame of `record` once, handing each to `gif` (when given)
/// and writing it into `frames_dir` (when not empty).
void render_episode(const EpisodeRecord& record, const RenderOptions& options, GifEncoder* gif,
                    const std::string& frames_dir) {
  namespace fs = std::filesystem;
  if (!frames_dir.empty()) {
    std::error_code ec;
    fs::create_directories(frames_dir, ec);
    VOMCTS_CHECK(!ec && fs::is_directory(frames_dir), frames_dir,
                 ": cannot create the frames folder", ec ? ": " + ec.message() : std::string());
  }
  ReplayRenderer renderer(options);
  const int n = frame_count(record);
  for (int k = 0; k < n; ++k) {
    const Image& image = renderer.frame(record, k);
    if (gif) gif->add_frame(image, k + 1 == n ? options.final_hold_cs : options.frame_delay_cs);
    if (!frames_dir.empty())
      write_png(image, (fs::path(frames_dir) / frame_file_name(k)).string());
  }
}

}  // namespace

std::string episode_gif(const EpisodeRecord& record, const RenderOptions& options) {
  GifEncoder gif(options.width, options.height);
  render_episode(record, options, &gif, "");
  return gif.finish();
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
  if (gif_path.empty()) {
    render_episode(record, options, nullptr, frames_dir);
    return;
  }
  GifEncoder gif(options.width, options.height);
  render_episode(record, options, &gif, frames_dir);
  write_file_atomically(gif_path, gif.finish());
}

void write_initial_png(const EpisodeRecord& record, const RenderOptions& options,
                       const std::string& png_path) {
  ReplayRenderer renderer(options);
  write_png(renderer.frame(record, 0), png_path);
}

}  // namespace vomcts::render
