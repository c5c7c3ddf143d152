#pragma once
// The rendering flags shared by `vomcts run`, `vomcts replay` and
// `vomcts render`: where to write the GIF / PNG frames, which overlays, and
// the picture's size and timing. Bad values fail while parsing, before any
// episode is run.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "sim/atomic_file.hpp"
#include "sim/episode.hpp"
#include "sim/record.hpp"

namespace vomcts::cli {

struct RenderFlags {
  std::string gif;         ///< --gif PATH: animated GIF of the episode
  std::string frames;      ///< --frames DIR: one PNG per frame
  std::string overlay;     ///< --overlay LIST
  std::string size = "640x640";  ///< --size WxH, px
  int delay_cs = 10;       ///< --delay: per-step frame time, 1/100 s
  int hold_cs = 200;       ///< --hold: final frame time, 1/100 s
  int antialias = 1;       ///< --antialias: supersampling factor, 1 = off

  bool wanted() const { return !gif.empty() || !frames.empty(); }
};

/// Adds --overlay, --size and --antialias to `cmd`; with `outputs` (a GIF or
/// frames of an episode), also --gif, --frames, --delay and --hold.
void add_render_flags(CLI::App& cmd, RenderFlags& flags, bool outputs = true);

/// The GIF and frames the flags ask for, drawn while an episode runs
/// (`vomcts run`) or from a whole record (`vomcts replay`), and written at
/// the end, all or none.
class RenderOutputs {
 public:
  /// Checks the options and the output paths before anything runs. Throws
  /// vomcts::Error (also when output is asked for and vomcts was built
  /// without the renderer).
  explicit RenderOutputs(const RenderFlags& flags);
  ~RenderOutputs();
  RenderOutputs(const RenderOutputs&) = delete;
  RenderOutputs& operator=(const RenderOutputs&) = delete;

  /// Draws each frame as its step completes (RunOptions::on_step); empty
  /// when no output is wanted.
  StepObserver observer();
  /// Draws what is left of `record` (the final frame at least), writes the
  /// files and prints one line per output. A failure leaves none of them.
  void write(const EpisodeRecord& record);
  /// The same in two halves, for commands with other outputs: stage() draws
  /// and stages the files into `out`; after out.commit(), report() prints.
  void stage(const EpisodeRecord& record, OutputSet& out);
  void report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};


/// Writes frame 0 of `record` (its initial state) as a PNG.
void write_render_png(const EpisodeRecord& record, const RenderFlags& flags,
                      const std::string& png_path);

}  // namespace vomcts::cli
