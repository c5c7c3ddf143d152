// `vomcts run` with the render flags: every output path is checked before the
// episode runs, a write failing later takes this run's other outputs with it,
// and --antialias is range-checked on every command that renders.
#include <gtest/gtest.h>

#include <filesystem>

#include "render/gif.hpp"
#include "sim/atomic_file.hpp"
#include "tests/tools/cli.hpp"

namespace vomcts {
namespace {

namespace fs = std::filesystem;
using testing_cli::count_lines;
using testing_cli::run_vomcts;
using testing_cli::TempDir;

const std::string kPaper = std::string(VOMCTS_SOURCE_DIR) + "/scenarios/paper.yaml";

/// `p` in double quotes, for the shell line (GCC 12 warns wrongly on "\"" + s).
std::string q(const fs::path& p) {
  std::string out = p.string();
  out.insert(out.begin(), '"');
  out.push_back('"');
  return out;
}

TEST(RunRenderFlags, BadGifFolderFailsBeforeTheEpisodeAndLeavesNoRecord) {
  TempDir dir("run_bad_gif");
  const auto r = run_vomcts("run " + kPaper + " --planner straight --seed 1 --out " +
                            q(dir / "ok.json") + " --gif /nonexistent/dir/x.gif");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("vomcts: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/dir/x.gif"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "ok.json"));
  EXPECT_TRUE(r.out.empty()) << r.out;  // no summary: the episode never ran
}

TEST(RunRenderFlags, EveryOutputPathIsCheckedFirst) {
  TempDir dir("run_bad_paths");
  dir.write("file", "x");
  const std::string run = "run " + kPaper + " --planner straight --seed 1 ";
  // --frames under a file, --out in a missing folder, --gif naming a folder.
  for (const std::string& bad :
       {"--gif " + q(dir / "e.gif") + " --frames " + q(dir / "file/frames"),
        "--gif " + q(dir / "e.gif") + " --out " + q(dir / "missing/ok.json"),
        "--out " + q(dir / "ok.json") + " --gif " + q(dir.path())}) {
    const auto r = run_vomcts(run + bad);
    EXPECT_EQ(r.exit_code, 1) << bad << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(dir.path().string()), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "e.gif")) << bad;
    EXPECT_FALSE(fs::exists(dir / "ok.json")) << bad;
  }
}

TEST(RunRenderFlags, OutAndGifMustNameDifferentFiles) {
  TempDir dir("run_same_path");
  fs::create_directories(dir / "sub");
  const std::string run = "run " + kPaper + " --planner straight --seed 1 ";
  // The same file, also spelled differently.
  for (const std::string& both : {"--out " + q(dir / "same.x") + " --gif " + q(dir / "same.x"),
                                  "--out " + q(dir / "same.x") + " --gif " + q(dir / "sub/../same.x")}) {
    const auto r = run_vomcts(run + both);
    EXPECT_EQ(r.exit_code, 1) << both << ": " << r.err;
    EXPECT_NE(r.err.find("name the same file"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "same.x"));
  }
}

TEST(RunRenderFlags, FramesOfALongerEarlierEpisodeAreRemoved) {
  TempDir dir("run_stale_frames");
  const std::string frames = q(dir / "frames");
  // mcts_vo_tree reaches the goal in 83 steps on seed 2 (84 frames); straight
  // hits an obstacle in step 15 on seed 1 (16 frames + the end = 17).
  ASSERT_EQ(run_vomcts("run " + kPaper + " --planner mcts_vo_tree --set simulations=50 --seed 2 --frames " +
                       frames).exit_code, 0);
  const auto count = [&] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir / "frames")) n += e.is_regular_file();
    return n;
  };
  const int first = count();
  ASSERT_GT(first, 40);
  ASSERT_EQ(run_vomcts("run " + kPaper + " --planner straight --seed 1 --frames " + frames).exit_code, 0);
  const int second = count();
  EXPECT_LT(second, first);
  EXPECT_TRUE(fs::exists(dir / "frames" / ("frame_" + std::string(5 - std::to_string(second - 1).size(), '0') +
                                           std::to_string(second - 1) + ".png")));
  // A file of the user's that is not a frame stays.
  dir.write("frames/notes.txt", "mine");
  ASSERT_EQ(run_vomcts("run " + kPaper + " --planner straight --seed 1 --frames " + frames).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "frames/notes.txt"));
}

TEST(RunRenderFlags, AWriteFailingAfterTheEpisodeRemovesWhatTheRunWrote) {
  TempDir dir("run_late_failure");
  // A folder where frame 2 should go: the paths check out, the write fails.
  fs::create_directories(dir / "frames" / "frame_00002.png" / "blocker");
  const auto r = run_vomcts("run " + kPaper + " --planner straight --seed 1 --max-steps 6 --out " +
                            q(dir / "ok.json") + " --gif " + q(dir / "e.gif") + " --frames " +
                            q(dir / "frames"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("frame_00002.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "ok.json"));
  EXPECT_FALSE(fs::exists(dir / "e.gif"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_00000.png"));
  EXPECT_FALSE(fs::exists(dir / "frames" / "frame_00001.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00002.png" / "blocker"));  // not ours
}

TEST(RunRenderFlags, AntialiasOutOfRangeIsOneLineNamingTheFlagOnEveryCommand) {
  TempDir dir("run_antialias_range");
  const std::string record = (dir / "e.json").string();
  ASSERT_EQ(run_vomcts("run " + kPaper + " --planner straight --max-steps 2 --out " + q(record))
                .exit_code,
            0);
  for (const std::string value : {"0", "5", "-1", "two"}) {
    for (const std::string& cmd :
         {"run " + kPaper + " --planner straight --max-steps 2 --gif " + q(dir / "x.gif"),
          "replay " + q(record) + " --gif " + q(dir / "x.gif"),
          "render " + kPaper + " --png " + q(dir / "x.png")}) {
      const auto r = run_vomcts(cmd + " --antialias " + value);
      EXPECT_NE(r.exit_code, 0) << cmd << " " << value;
      EXPECT_EQ(count_lines(r.err), 1) << r.err;
      EXPECT_NE(r.err.find("--antialias"), std::string::npos) << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(dir / "x.gif"));
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(RunRenderFlags, AntialiasedRunEqualsItsReplay) {
  TempDir dir("run_antialias");
  const std::string run = "run " + kPaper + " --planner straight --seed 1 --max-steps 5 ";
  ASSERT_EQ(run_vomcts(run + "--out " + q(dir / "e.json") + " --gif " + q(dir / "run.gif") +
                       " --antialias 2")
                .exit_code,
            0);
  ASSERT_EQ(run_vomcts("replay " + q(dir / "e.json") + " --gif " + q(dir / "replay.gif") +
                       " --antialias 2")
                .exit_code,
            0);
  ASSERT_EQ(run_vomcts("replay " + q(dir / "e.json") + " --gif " + q(dir / "plain.gif"))
                .exit_code,
            0);
  const std::string smooth = read_text_file((dir / "run.gif").string());
  EXPECT_EQ(smooth, read_text_file((dir / "replay.gif").string()));
  EXPECT_NE(smooth, read_text_file((dir / "plain.gif").string()));
  const render::DecodedGif gif = render::decode_gif(smooth);
  EXPECT_EQ(gif.width, 640);
  EXPECT_EQ(gif.height, 640);
  EXPECT_EQ(gif.frames.size(), 6u);
}

}  // namespace
}  // namespace vomcts
