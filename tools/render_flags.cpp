#include "tools/render_flags.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <iostream>

#include "core/error.hpp"
#include "tools/run_setup.hpp"
#ifdef VOMCTS_HAVE_RENDER
#include "render/replay.hpp"
#endif

namespace vomcts::cli {

namespace {

/// "640x480" -> (640, 480); throws vomcts::Error otherwise. Digits only, so
/// no sign, no octal and no sscanf overflow (undefined behaviour).
std::pair<int, int> parse_size(const std::string& text) {
  const auto side = [](const std::string& digits) {
    const bool plain = !digits.empty() && digits.size() <= 4 &&
                       std::all_of(digits.begin(), digits.end(),
                                   [](unsigned char c) { return std::isdigit(c) != 0; });
    return plain ? std::stoi(digits) : -1;
  };
  const std::size_t x = text.find_first_of("xX");
  const int w = x == std::string::npos ? -1 : side(text.substr(0, x));
  const int h = x == std::string::npos ? -1 : side(text.substr(x + 1));
  VOMCTS_CHECK(w >= 64 && h >= 64 && w <= 8192 && h <= 8192, "'", text,
               "' is not WIDTHxHEIGHT with both in 64..8192 px");
  return {w, h};
}

/// A CLI11 check that runs `parse` and reports its vomcts::Error. CLI11
/// prefixes the flag itself, so a message that already starts with it
/// ("--overlay: ...", from the renderer) loses that prefix here.
template <typename Parse>
std::function<std::string(const std::string&)> validator(const std::string& flag, Parse parse) {
  return [flag, parse](const std::string& text) {
    try {
      parse(text);
      return std::string();
    } catch (const Error& e) {
      std::string message = e.what();
      if (message.rfind(flag + ": ", 0) == 0) message.erase(0, flag.size() + 2);
      return message;
    }
  };
}

#ifdef VOMCTS_HAVE_RENDER
render::RenderOptions options_of(const RenderFlags& flags) {
  render::RenderOptions o;
  std::tie(o.width, o.height) = parse_size(flags.size);
  o.overlays = render::parse_overlays(flags.overlay);
  o.frame_delay_cs = flags.delay_cs;
  o.final_hold_cs = flags.hold_cs;
  o.antialias = flags.antialias;
  return o;
}
#endif

#ifndef VOMCTS_HAVE_RENDER
[[noreturn]] void no_renderer() {
  throw Error("this vomcts was built without the renderer (VOMCTS_BUILD_RENDER=OFF)");
}
#endif

}  // namespace

void add_render_flags(CLI::App& cmd, RenderFlags& flags, bool outputs) {
  if (outputs) {
    cmd.add_option("--gif", flags.gif, "Write the episode as an animated GIF")->check(non_empty_path())->type_name("PATH");
    cmd.add_option("--frames", flags.frames, "Write every frame as DIR/frame_NNNNN.png")
        ->check(non_empty_path())
        ->type_name("DIR");
  }
#ifdef VOMCTS_HAVE_RENDER
  cmd.add_option("--overlay", flags.overlay,
                 "Overlays, comma-separated: vo, tree, radii, trails, contacts, all, none")
      ->type_name("LIST")
      ->check(validator("--overlay", [](const std::string& s) { render::parse_overlays(s); }));
#else
  cmd.add_option("--overlay", flags.overlay, "Overlays (this build has no renderer)");
#endif
  cmd.add_option("--size", flags.size, "Image size in pixels")
      ->type_name("WxH")
      ->capture_default_str()
      ->check(validator("--size", parse_size));
  if (outputs) {  // GIF timing: `render` writes one PNG, so it has neither (refused, not ignored)
    cmd.add_option("--delay", flags.delay_cs, "GIF time per step, 1/100 s")
        ->capture_default_str()
        ->transform(decimal_in(0, 65535));
    cmd.add_option("--hold", flags.hold_cs, "GIF time of the final frame, 1/100 s")
        ->capture_default_str()
        ->transform(decimal_in(0, 65535));
  }
  cmd.add_option("--antialias", flags.antialias,
                 "Anti-aliasing: draw at N times the size and average N x N blocks "
                 "(1 = off: exact palette colours)")
      ->type_name("N")
      ->capture_default_str()
      ->transform(decimal_in(1, 4));
}

struct RenderOutputs::Impl {
  RenderFlags flags;
#ifdef VOMCTS_HAVE_RENDER
  std::unique_ptr<render::EpisodeFrames> frames;
#endif
};

RenderOutputs::RenderOutputs(const RenderFlags& flags) : impl_(std::make_unique<Impl>()) {
  impl_->flags = flags;
  if (!flags.wanted()) return;
#ifdef VOMCTS_HAVE_RENDER
  if (!flags.gif.empty()) check_output_file("--gif", flags.gif);
  if (!flags.frames.empty()) check_output_folder("--frames", flags.frames);
  impl_->frames = std::make_unique<render::EpisodeFrames>(options_of(flags), !flags.gif.empty(),
                                                          !flags.frames.empty());
#else
  no_renderer();
#endif
}

RenderOutputs::~RenderOutputs() = default;

StepObserver RenderOutputs::observer() {
#ifdef VOMCTS_HAVE_RENDER
  if (impl_->frames) return impl_->frames->observer();
#endif
  return {};
}

void RenderOutputs::write(const EpisodeRecord& record) {
  OutputSet out;
  stage(record, out);
  out.commit();
  report();
}

void RenderOutputs::stage(const EpisodeRecord& record, OutputSet& out) {
#ifdef VOMCTS_HAVE_RENDER
  if (!impl_->frames) return;
  impl_->frames->finish(record);
  impl_->frames->stage(out, impl_->flags.gif, impl_->flags.frames);
#else
  (void)record;
  (void)out;
#endif
}

void RenderOutputs::report() const {
#ifdef VOMCTS_HAVE_RENDER
  if (!impl_->frames) return;
  const RenderFlags& flags = impl_->flags;
  const int frames = impl_->frames->frames_drawn();
  if (!flags.gif.empty())
    std::cout << "wrote " << flags.gif << " (" << frames << (frames == 1 ? " frame)\n" : " frames)\n");
  if (!flags.frames.empty())
    std::cout << "wrote " << frames << (frames == 1 ? " frame to " : " frames to ") << flags.frames << "\n";
#endif
}

void write_render_png(const EpisodeRecord& record, const RenderFlags& flags,
                      const std::string& png_path) {
#ifdef VOMCTS_HAVE_RENDER
  render::write_initial_png(record, options_of(flags), png_path);
  std::cout << "wrote " << png_path << "\n";
#else
  (void)record;
  (void)flags;
  (void)png_path;
  no_renderer();
#endif
}

}  // namespace vomcts::cli
