// Recorded pedestrians (sim/crowd/recorded.cpp): obsmat and trajnet readers,
// interpolation, gaps, crops, map.xml, bad rows, the shared ETH/UCY scenes.
#include "sim/crowd/recorded.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "tests/sim/crowd/crowd_util.hpp"

namespace vomcts {
namespace {

const Bounds kEverywhere{Vec2(-1e6, -1e6), Vec2(1e6, 1e6)};

std::string row(double frame, int id, double x, double y) {
  std::ostringstream s;
  s.precision(10);
  s << std::scientific << frame << "  " << double(id) << "  " << x << "  0.0e+00  " << y
    << "  0.0e+00  0.0e+00  0.0e+00\n";
  return s.str();
}

RecordedScene parse(const std::string& text, double spf = 0.04) {
  return parse_recorded(text, "scene.txt", RecordedFormat::obsmat, spf, SceneTransform{});
}

TEST(Obsmat, InterpolationIsExactAtAnnotationsAndLinearBetween) {
  // One person, annotated every 10 frames (0.4 s at 25 fps).
  const RecordedScene s = parse(row(10, 1, 0, 0) + row(20, 1, 1, 0) + row(30, 1, 1, 2));
  ASSERT_EQ(s.tracks->size(), 1u);
  const RecordedTrack& t = s.tracks->front();
  EXPECT_DOUBLE_EQ(s.annotation_step, 0.4);
  EXPECT_EQ(*sample_track(t, 0.4, 0.8, kEverywhere), Vec2(0, 0));
  EXPECT_EQ(*sample_track(t, 0.8, 0.8, kEverywhere), Vec2(1, 0));
  EXPECT_EQ(*sample_track(t, 1.2, 0.8, kEverywhere), Vec2(1, 2));
  const Vec2 mid = *sample_track(t, 1.0, 0.8, kEverywhere);
  EXPECT_NEAR(mid.x(), 1.0, 1e-12);
  EXPECT_NEAR(mid.y(), 1.0, 1e-12);
  // It exists from its first to its last annotation only.
  EXPECT_FALSE(sample_track(t, 0.39, 0.8, kEverywhere));
  EXPECT_FALSE(sample_track(t, 1.21, 0.8, kEverywhere));
  // 1 m in 0.4 s, 2 m in 0.4 s.
  EXPECT_DOUBLE_EQ(track_max_speed(t, 0.8), 5.0);
}

TEST(Obsmat, AGapLongerThanMaxGapHidesThePerson) {
  // Annotated at 10, 20, then 60 (a gap of 4 steps), then 70.
  const RecordedScene s = parse(row(10, 3, 0, 0) + row(20, 3, 1, 0) + row(60, 3, 5, 0) + row(70, 3, 6, 0));
  const RecordedTrack& t = s.tracks->front();
  EXPECT_TRUE(sample_track(t, 0.6, 0.8, kEverywhere));   // inside a normal step
  EXPECT_FALSE(sample_track(t, 1.2, 0.8, kEverywhere));  // inside the gap: hidden
  EXPECT_EQ(*sample_track(t, 2.4, 0.8, kEverywhere), Vec2(5, 0));  // back at the next annotation
  EXPECT_TRUE(sample_track(t, 1.2, 2.0, kEverywhere));   // a longer max_gap interpolates through
  // The speed across the hidden gap does not count.
  EXPECT_DOUBLE_EQ(track_max_speed(t, 0.8), 2.5);
}

TEST(Obsmat, CropAndTransform) {
  SceneTransform t;
  t.flip_x = true;
  t.rotate = kPi / 2;
  t.translate = Vec2(10, 0);
  // (1, 0) -> flip (-1, 0) -> rotate (0, -1) -> translate (10, -1).
  const Vec2 p = t.apply(Vec2(1, 0));
  EXPECT_NEAR(p.x(), 10.0, 1e-12);
  EXPECT_NEAR(p.y(), -1.0, 1e-12);
  const RecordedScene s = parse(row(0, 1, 0, 0) + row(10, 1, 4, 0));
  const Bounds crop{Vec2(-1, -1), Vec2(2, 1)};
  EXPECT_TRUE(sample_track(s.tracks->front(), 0.1, 0.8, crop));    // at x = 1
  EXPECT_FALSE(sample_track(s.tracks->front(), 0.3, 0.8, crop));   // at x = 3: outside
}

void expect_error(const std::string& text, const std::string& what) {
  try {
    parse(text);
    ADD_FAILURE() << "no error for: " << text;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Obsmat, BadRowsNameFileAndLine) {
  const std::string ok = row(10, 1, 0, 0);
  expect_error(ok + "1.0e+01 2.0e+00 1.0 0.0 1.0 0.0 0.0\n", "scene.txt:2: expected 8 numbers");
  expect_error(ok + "1.0e+01 2.0e+00 nan 0.0 1.0 0.0 0.0 0.0\n", "scene.txt:2: field 3 is not finite");
  expect_error(ok + row(20, 1, 0, 0) + row(15, 1, 0, 0), "scene.txt:3: frame 15 of pedestrian 1 goes backwards");
  expect_error(ok + row(20, 2, 0, 0) + row(10, 1, 1, 1), "scene.txt:3: pedestrian 1 is listed twice at frame 10");
  expect_error(ok + "1.0e+01 2.0e+00 x 0.0 1.0 0.0 0.0 0.0\n", "scene.txt:2: a field is not a number");
  expect_error(row(10.5, 1, 0, 0), "scene.txt:1: frame 10.5 is not a whole number");
  expect_error("", "scene.txt: no annotation rows");
}

TEST(Obsmat, AMillionRowsLoad) {
  std::string text;
  text.reserve(1u << 26);
  for (int f = 0; f < 1000; ++f)
    for (int id = 0; id < 1000; ++id)
      text += std::to_string(f * 10) + " " + std::to_string(id) + " 1 0 2 0 0 0\n";
  const RecordedScene s = parse(text);
  EXPECT_EQ(s.tracks->size(), 1000u);
  EXPECT_EQ(s.frames, 1000);
}

TEST(Trajnet, ReadsTrackRecords) {
  const std::string text =
      "{\"scene\": {\"id\": 0, \"p\": 4, \"s\": 0, \"e\": 20, \"fps\": 2.5}}\n"
      "{\"track\": {\"f\": 0, \"p\": 4, \"x\": 1.0, \"y\": 2.0}}\n"
      "{\"track\": {\"f\": 10, \"p\": 4, \"x\": 2.0, \"y\": 2.0}}\n";
  const RecordedScene s = parse_recorded(text, "t.ndjson", RecordedFormat::trajnet, 0.04, SceneTransform{});
  ASSERT_EQ(s.tracks->size(), 1u);
  EXPECT_EQ(s.tracks->front().source_id, 4);
  EXPECT_EQ(*sample_track(s.tracks->front(), 0.2, 0.8, kEverywhere), Vec2(1.5, 2.0));
  try {
    parse_recorded(text + "{\"track\": {\"f\": 5, \"p\": 4, \"x\": 1.0}}\n", "t.ndjson", RecordedFormat::trajnet,
                   0.04, SceneTransform{});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("t.ndjson:4: track.y"), std::string::npos) << e.what();
  }
}

TEST(MapXml, ReadsLineSegments) {
  const std::string xml =
      "<Trial>\n<Lines>\n  <Line x1=\"0\" y1=\"1\" x2=\"3\" y2=\"1\" thickness=\"1\" />\n"
      "  <Line x1=\"3\" y1=\"1\" x2=\"3\" y2=\"-2.5\" thickness=\"1\" />\n</Lines>\n</Trial>\n";
  const std::vector<Segment> w = parse_map_xml(xml, "map.xml", SceneTransform{});
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[1].b, Vec2(3, -2.5));
  try {
    parse_map_xml("<Line x1=\"0\" y1=\"1\" x2=\"3\" />\n", "map.xml", SceneTransform{});
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("map.xml:1: <Line> without y2"), std::string::npos) << e.what();
  }
}

/// ../shared/datasets beside the checkout, or "" (the caller skips).
std::string datasets() {
  const std::filesystem::path p = std::filesystem::path(VOMCTS_SOURCE_DIR) / ".." / "shared" / "datasets";
  return std::filesystem::is_directory(p) ? p.lexically_normal().string() : "";
}

TEST(SharedScenes, CountsMatchTheReadme) {
  const std::string root = datasets();
  if (root.empty()) GTEST_SKIP() << VOMCTS_SOURCE_DIR << "/../shared/datasets is absent";
  struct Expected { const char* folder; double fps; std::size_t people; int frames; };
  for (const Expected& e : {Expected{"eth/seq_eth", 15, 360, 1448}, Expected{"eth/seq_hotel", 25, 390, 1168},
                            Expected{"ucy/zara01", 25, 148, 866}, Expected{"ucy/zara02", 25, 204, 1052},
                            Expected{"ucy/students03", 25, 428, 540}}) {
    const RecordedScene s = load_recorded(root + "/" + e.folder + "/obsmat.txt", RecordedFormat::obsmat,
                                          1.0 / e.fps, SceneTransform{});
    EXPECT_EQ(s.tracks->size(), e.people) << e.folder;
    EXPECT_EQ(s.frames, e.frames) << e.folder;
    EXPECT_NEAR(s.annotation_step, 0.4, 1e-12) << e.folder;
    if (std::string(e.folder) != "ucy/students03") {
      EXPECT_GE(load_map_xml(root + "/" + e.folder + "/map.xml", SceneTransform{}).size(), 4u) << e.folder;
    }
  }
}

TEST(RecordedEntry, DeclaredSpeedIsCheckedLikeEveryLoaderOrWarnsWithSpeedCheckWarn) {
  // One person walking 1 m/s (0.4 m per 0.4 s annotation), declared 0.5 m/s.
  const auto dir = std::filesystem::temp_directory_path() / "vomcts_recorded_speed_check";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "walk.txt");
    for (int k = 0; k < 10; ++k) f << row(780 + 6 * k, 1, 2.0 + 0.4 * k, 3.0);
  }
  const std::string head =
      "map: {width: 10, height: 10}\nrobot: {start: [1, 8], goal: [9, 9]}\n"
      "episode: {dt: 0.4, substeps: 4, max_steps: 20}\n"
      "obstacles:\n  - {recorded: walk.txt, fps: 15, max_speed: 0.5";
  try {
    parse_scenario(head + "}\n", "s.yaml", dir.string());
    ADD_FAILURE() << "a bound the data break loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("pedestrian 1 moves at up to 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("speed_check: warn"), std::string::npos) << e.what();
  }
  const Scenario s = parse_scenario(head + ", speed_check: warn}\n", "s.yaml", dir.string());
  ASSERT_EQ(s.recorded.size(), 1u);
  EXPECT_EQ(s.recorded[0].max_speed, 0.5);  // the declaration stands
  World w(s, 0);
  int warnings = 0;
  for (int k = 0; k < 5; ++k)
    for (const std::string& m : w.step({0.0, 0.0}).warnings) warnings += m.find("faster") != std::string::npos;
  EXPECT_GT(warnings, 0) << "the world counts the person outrunning its declared speed";
  std::filesystem::remove_all(dir);
}

TEST(RecordedEntry, AWindowDoesNotStartWithSomeoneOnTheRobot) {
  // Person 1 stands on the robot's start [2, 5] for 2 s (annotations every
  // 0.4 s), then walks off along +y at 1 m/s; person 2 stands far away.
  const auto dir = std::filesystem::temp_directory_path() / "vomcts_recorded_start_clearance";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "scene.txt");
    for (int k = 0; k < 40; ++k) {
      const double y = k <= 5 ? 5.0 : 5.0 + 0.4 * (k - 5);
      f << row(6 * k, 1, 2.0, std::min(y, 9.5)) << row(6 * k, 2, 8.0, 2.0);
    }
  }
  auto scenario = [&](const std::string& extra) {
    return parse_scenario("map: {width: 10, height: 10}\nrobot: {start: [2, 5], goal: [9, 5]}\n"
                          "episode: {dt: 0.4, substeps: 4, max_steps: 10}\n"
                          "obstacles:\n  - {recorded: scene.txt, fps: 15, window_stride: 8" + extra + "}\n",
                          "s.yaml", dir.string());
  };
  auto person1_at_start = [](const Scenario& s) {
    for (const ObstacleSpec& o : resolve_obstacles(s, 0))
      if (o.behaviour.recorded.tracks && (*o.behaviour.recorded.tracks)[o.behaviour.recorded.track].source_id == 1)
        return std::pair(o.behaviour.recorded.time_offset, o.position);
    return std::pair(-1.0, Vec2(Vec2::Zero()));
  };
  // Clearance 0.9 m: robot disc 0.3 + person 0.3 + 0.9 m = 1.5 m from the
  // start; the person is 1.6 m up at k = 9 (y = 6.6), 3.6 s into the recording.
  EXPECT_NEAR(person1_at_start(scenario(", start_clearance: 0.9")).first, 3.6, 1e-9);
  // The default (RecordedSource::start_clearance) holds at the chosen start.
  const auto [t, p] = person1_at_start(scenario(""));
  EXPECT_GT(t, 0.0);
  EXPECT_GE((p - Vec2(2, 5)).norm() - 0.6, RecordedSource{}.start_clearance);
  // Clearance 0 still refuses an overlap: the first start where the discs are apart.
  EXPECT_NEAR(person1_at_start(scenario(", start_clearance: 0")).first, 2.8, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(SharedScenes, ScenariosLoadAndSeedsSelectWindows) {
  if (datasets().empty()) GTEST_SKIP() << VOMCTS_SOURCE_DIR << "/../shared/datasets is absent";
  for (const char* name : {"eth", "hotel", "zara01", "zara02", "students03"}) {
    const Scenario s = load_scenario(std::string(VOMCTS_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const auto a = resolve_obstacles(s, 0), b = resolve_obstacles(s, 1);
    EXPECT_GT(a.size(), 3u) << name << ": an episode meets people";
    ASSERT_FALSE(b.empty()) << name;
    EXPECT_NE(a.front().behaviour.recorded.time_offset, b.front().behaviour.recorded.time_offset) << name;
    // The data respect the max_speed planners are told: no warning from the world.
    World w(s, 0);
    for (int k = 0; k < 40; ++k) {
      const WorldStepResult r = w.step({0.0, s.robot.heading});
      for (const std::string& warning : r.warnings) EXPECT_EQ(warning.find("faster"), std::string::npos) << name << ": " << warning;
    }
  }
}

}  // namespace
}  // namespace vomcts
