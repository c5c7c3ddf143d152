// Cost of rendering replays at 640x640: per frame (draw, draw + GIF encode,
// draw + PNG encode) and a whole 100-step episode GIF. Target: the 100-step
// GIF in under 1.5 s on the project's 2-core machine (docs/rendering.md).
//
// CPU times are the whole process's (llvmpipe rasterises on its own threads).
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "render/gif.hpp"
#include "render/png.hpp"
#include "render/replay.hpp"
#include "tests/render/test_records.hpp"

namespace {

using namespace vomcts;
using namespace vomcts::render;

/// The paper's load: 40 obstacles, 100 steps, VO intervals and 12 root actions per step.
const EpisodeRecord& paper_like_record() {
  static const EpisodeRecord record = render::testing::moving_record(100, 40);
  return record;
}

RenderOptions options_for(int overlays) {
  RenderOptions o;
  if (overlays) o.overlays = parse_overlays("all");
  return o;
}

void BM_DrawFrame(benchmark::State& state) {
  const EpisodeRecord& r = paper_like_record();
  ReplayRenderer renderer(options_for(static_cast<int>(state.range(0))));
  int k = 0;
  for (auto _ : state) {
    const Image& image = renderer.frame(r, k);
    benchmark::DoNotOptimize(image.rgb.data());
    k = (k + 1) % frame_count(r);
  }
  state.SetLabel(state.range(0) ? "overlays all" : "no overlays");
}
BENCHMARK(BM_DrawFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_DrawAndGifFrame(benchmark::State& state) {
  const EpisodeRecord& r = paper_like_record();
  const RenderOptions options = options_for(static_cast<int>(state.range(0)));
  ReplayRenderer renderer(options);
  GifEncoder gif(options.width, options.height);
  int k = 0;
  for (auto _ : state) {
    gif.add_frame(renderer.frame(r, k), options.frame_delay_cs);
    k = (k + 1) % frame_count(r);
  }
  const std::string bytes = gif.finish();
  state.counters["bytes_per_frame"] =
      static_cast<double>(bytes.size()) / static_cast<double>(gif.frame_count());
  state.SetLabel(state.range(0) ? "overlays all" : "no overlays");
}
BENCHMARK(BM_DrawAndGifFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_DrawAndPngFrame(benchmark::State& state) {
  const EpisodeRecord& r = paper_like_record();
  ReplayRenderer renderer(options_for(static_cast<int>(state.range(0))));
  int k = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    bytes += encode_png(renderer.frame(r, k)).size();
    k = (k + 1) % frame_count(r);
  }
  state.counters["bytes_per_frame"] =
      static_cast<double>(bytes) / static_cast<double>(state.iterations());
  state.SetLabel(state.range(0) ? "overlays all" : "no overlays");
}
BENCHMARK(BM_DrawAndPngFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

/// The target: a whole 100-step episode (101 frames) to GIF bytes, context
/// creation included.
void BM_Episode100Gif(benchmark::State& state) {
  const EpisodeRecord& r = paper_like_record();
  const RenderOptions options = options_for(static_cast<int>(state.range(0)));
  std::size_t size = 0;
  for (auto _ : state) {
    const std::string bytes = episode_gif(r, options);
    size = bytes.size();
    benchmark::DoNotOptimize(bytes.data());
  }
  state.counters["gif_bytes"] = static_cast<double>(size);
  state.SetLabel(state.range(0) ? "overlays all" : "no overlays");
}
BENCHMARK(BM_Episode100Gif)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
