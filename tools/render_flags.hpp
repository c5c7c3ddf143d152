#pragma once
// The rendering flags shared by `vomcts run`, `vomcts replay` and
// `vomcts render`: where to write the GIF / PNG frames, which overlays, and
// the picture's size and timing. Bad values fail while parsing, before any
// episode is run.
#include <CLI/CLI.hpp>
#include <string>

#include "sim/record.hpp"

namespace vomcts::cli {

struct RenderFlags {
  std::string gif;         ///< --gif PATH: animated GIF of the episode
  std::string frames;      ///< --frames DIR: one PNG per frame
  std::string overlay;     ///< --overlay LIST
  std::string size = "640x640";  ///< --size WxH, px
  int delay_cs = 10;       ///< --delay: per-step frame time, 1/100 s
  int hold_cs = 200;       ///< --hold: final frame time, 1/100 s

  bool wanted() const { return !gif.empty() || !frames.empty(); }
};

/// Adds --overlay, --size, --delay and --hold to `cmd`; with `outputs`,
/// also --gif and --frames.
void add_render_flags(CLI::App& cmd, RenderFlags& flags, bool outputs = true);

/// Writes the GIF and frames the flags ask for (nothing when none); prints
/// one line per file. Throws vomcts::Error (also when vomcts was built
/// without the renderer and output was asked for).
void write_render_outputs(const EpisodeRecord& record, const RenderFlags& flags);

/// Writes frame 0 of `record` (its initial state) as a PNG.
void write_render_png(const EpisodeRecord& record, const RenderFlags& flags,
                      const std::string& png_path);

}  // namespace vomcts::cli
