// Scenario files: the shipped ones load, and malformed ones fail with
// "file:line:col: field: what" naming the right line and field.
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace vomcts {
namespace {

struct BadCase {
  const char* label;
  const char* yaml;
  int line;            // 1-based line the message must name
  const char* field;   // the field the message must name
  const char* what;    // a phrase of the explanation
};

const BadCase kBad[] = {
    {"typo in a top-level key", "name: x\nobstacels: []\n", 2, "obstacels", "unknown key"},
    {"typo in a robot key", "robot:\n  start: [1, 1]\n  max_sped: 0.3\n", 3, "robot.max_sped",
     "unknown key"},
    {"wrong type", "episode:\n  substeps: twenty\n", 2, "episode.substeps", "expected an integer"},
    {"out of range", "reward:\n  gamma: 1.5\n", 2, "reward.gamma", "out of range"},
    {"not finite", "robot:\n  max_speed: .inf\n", 2, "robot.max_speed", "finite number"},
    {"robot outside the map", "map: {width: 10, height: 10}\nrobot:\n  start: [12, 1]\n", 3,
     "robot.start", "not inside the map"},
    {"robot inside a wall", "walls:\n  - [[1, 0.5], [1, 3]]\nrobot:\n  start: [1.1, 1]\n", 4,
     "robot.start", "overlaps a wall"},
    {"goal outside the map", "robot:\n  start: [1, 1]\n  goal: [11, 9]\n", 3, "robot.goal",
     "outside the map"},
    {"obstacle outside the map", "obstacles:\n  - position: [10.1, 5]\n", 2,
     "obstacles[0].position", "not inside the map"},
    {"obstacle in a wall", "walls: [[[5, 1], [5, 9]]]\nobstacles:\n  - {position: [5.1, 5]}\n", 3,
     "obstacles[0].position", "overlaps a wall"},
    {"unknown behaviour", "obstacles:\n  - position: [5, 5]\n    behaviour: {type: zigzag}\n", 3,
     "obstacles[0].behaviour.type", "not one of"},
    {"unreadable playback", "obstacles:\n  - playback: /nonexistent/obs.csv\n", 2,
     "obstacles[0].playback", "no such file"},
    {"bad collision mode", "episode:\n  collision: distance\n", 2, "episode.collision",
     "not one of"},
    {"wall leaves the map", "walls:\n  - [[1, 1], [11, 1]]\n", 2, "walls[0]", "leaves the map"},
    {"too few sub-steps for Box2D", "robot: {max_speed: 50}\nepisode:\n  substeps: 1\n", 3,
     "episode.substeps", "at most 2 m"},
    {"vector of the wrong size", "robot:\n  start: [1, 1, 1]\n", 2, "robot.start",
     "expected [x, y]"},
    {"entry that is no obstacle", "obstacles:\n  - {radius: 0.2}\n", 2, "obstacles[0]",
     "needs one of"},
    {"duplicate ids", "obstacles:\n  - {id: 3, position: [5, 5]}\n  - {id: 3, position: [6, 6]}\n",
     3, "obstacles[1].id", "used twice"},
    {"yaml syntax", "robot: {start: [1, 1]\nepisode: {}\n", 0, "(syntax)", ""},
};

class BadScenario : public testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, ErrorNamesFileLineAndField) {
  const BadCase& c = GetParam();
  try {
    parse_scenario(c.yaml, "bad.yaml");
    FAIL() << c.label << ": accepted";
  } catch (const Error& e) {
    const std::string msg = e.what();
    if (c.line > 0) EXPECT_EQ(msg.rfind("bad.yaml:" + std::to_string(c.line) + ":", 0), 0u) << msg;
    else EXPECT_EQ(msg.rfind("bad.yaml:", 0), 0u) << msg;
    EXPECT_NE(msg.find(std::string(": ") + c.field + ": "), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

INSTANTIATE_TEST_SUITE_P(Malformed, BadScenario, testing::ValuesIn(kBad),
                         [](const auto& info) { return "case" + std::to_string(info.index); });

TEST(Scenario, EveryShippedFileLoads) {
  int n = 0, skipped = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(VOMCTS_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    if (e.path().filename().string().rfind("playback", 0) == 0 &&
        !std::filesystem::exists(std::string(VOMCTS_SOURCE_DIR) + "/../shared/paper/obstacles")) {
      ++skipped;  // needs the paper folder beside the project
      continue;
    }
    EXPECT_NO_THROW(resolve_obstacles(load_scenario(e.path().string()), 1)) << e.path();
    ++n;
  }
  EXPECT_GE(n + skipped, 6);
  EXPECT_GE(n, 5);
}

TEST(Scenario, PaperPresetFollowsTheCode) {
  const Scenario s = load_scenario(std::string(VOMCTS_SOURCE_DIR) + "/scenarios/paper.yaml");
  const auto obstacles = resolve_obstacles(s, 1);
  ASSERT_EQ(obstacles.size(), 40u);
  for (const ObstacleSpec& o : obstacles) {
    EXPECT_EQ(o.position.x(), std::floor(o.position.x()));  // integer grid points
    EXPECT_GE((o.position - s.robot.start).norm(), 2.0);
    EXPECT_EQ(o.radius, 0.2);
  }
  EXPECT_EQ(s.episode.max_steps, 1000);
  EXPECT_EQ(s.reward.gamma, 0.7);
}

TEST(Scenario, MissingFileIsAClearError) {
  EXPECT_THROW(load_scenario("/nonexistent/x.yaml"), Error);
  EXPECT_THROW(load_scenario(VOMCTS_SOURCE_DIR), Error);  // a directory
}

TEST(Playback, BadCsvLineIsNamed) {
  const auto path = std::filesystem::temp_directory_path() / "vomcts_bad_playback.csv";
  std::ofstream(path) << "step,id,x,y\n0,0,1.0,2.0\n1,0,abc,2.0\n";
  try {
    load_playback(path.string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(":3: expected step,id,x,y"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Playback, RemovedColumnEndsATrackAfterItsLastMove) {
  // Four-column files (the reference's) and five-column ones mix freely.
  const auto p = parse_playback("step,id,x,y,removed\n0,0,1,1,0\n1,0,1.5,1,1\n0,1,2,2\n1,1,2,2.5\n", "x.csv");
  ASSERT_EQ(p->positions.size(), 2u);
  EXPECT_EQ(p->positions.at(0).size(), 2u);  // the removal row is the track's last position
  EXPECT_EQ(p->positions.at(0).back().x(), 1.5);
  EXPECT_EQ(p->removed_after_last_row, std::set<int>{0});
}

TEST(Playback, RemovedColumnErrorsNameTheLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"0,0,1,1\n1,0,1,2,2\n", "x.csv:2: expected step,id,x,y[,removed]"},
      {"0,0,1,1\n1,0,1,2,yes\n", "x.csv:2: expected step,id,x,y[,removed]"},
      {"0,0,1,1,1\n", "x.csv:1: obstacle 0 is marked removed at step 0"},
      {"0,0,1,1\n1,0,1,2,1\n2,0,1,3\n", "x.csv:3: obstacle 0 listed at step 2 after its removal at step 1"},
  };
  for (const auto& [csv, message] : cases) {
    try {
      parse_playback(csv, "x.csv");
      ADD_FAILURE() << csv;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

// --- Playback files are streamed (read twice in chunks, never held whole) ---

/// A CSV of `tracks` obstacles over `steps` steps in shuffled line order, with
/// what the reader must cope with: a header, comments, blank and CRLF lines,
/// gaps (a track ends at its first missing step), rows after a gap, obstacles
/// absent at step 0, removal rows, and no newline after the last line. Long
/// enough (~600 KB) that many lines cross the reader's 64 KiB chunks.
std::string awkward_playback_csv(std::uint64_t seed, int tracks, int steps) {
  Rng rng(seed);
  std::vector<std::string> lines;
  for (int id = 0; id < tracks; ++id) {
    const int first = rng.bernoulli(0.1) ? 1 + static_cast<int>(rng.below(5)) : 0;
    const int gap = rng.bernoulli(0.3) ? static_cast<int>(rng.below(steps)) : -1;
    const int removal = rng.bernoulli(0.2) ? 1 + static_cast<int>(rng.below(steps - 1)) : -1;
    for (int t = first; t < steps; ++t) {
      if (t == gap) continue;
      if (removal >= 0 && t > removal && (gap < 0 || gap > removal)) break;
      std::string line = detail::concat(t, ",", id, ",", rng.uniform(0.0, 10.0), ",", rng.uniform(0.0, 10.0));
      if (t == removal) line += ",1";
      else if (rng.bernoulli(0.1)) line += ",0";
      if (rng.bernoulli(0.05)) line += "\r";
      lines.push_back(line);
    }
  }
  for (std::size_t k = lines.size(); k > 1; --k) std::swap(lines[k - 1], lines[rng.below(k)]);
  std::string text = "step,id,x,y\n# made by the test\n";
  for (std::size_t k = 0; k < lines.size(); ++k) {
    text += lines[k];
    if (k % 997 == 0) text += "\n\n# a comment line between rows";
    if (k + 1 < lines.size()) text += "\n";
  }
  return text;
}

/// What the file means, read the plainest way (every row in a map): the
/// rows of each obstacle listed at step 0, from step 0 up to its first gap,
/// ending at a removal row.
std::map<int, std::vector<Vec2>> plain_tracks(const std::string& text, std::set<int>& removed) {
  std::map<std::pair<int, int>, std::pair<Vec2, bool>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#' || line.rfind("step", 0) == 0) continue;
    std::istringstream f(line);
    std::string step, id, x, y, rem;
    std::getline(f, step, ',');
    std::getline(f, id, ',');
    std::getline(f, x, ',');
    std::getline(f, y, ',');
    std::getline(f, rem, ',');
    rows[{std::stoi(id), std::stoi(step)}] = {Vec2(std::stod(x), std::stod(y)), rem == "1"};
  }
  std::map<int, std::vector<Vec2>> tracks;
  for (const auto& [key, row] : rows) {
    const auto [id, step] = key;
    if (step == 0) tracks[id];
    auto it = tracks.find(id);
    if (it == tracks.end() || static_cast<int>(it->second.size()) != step || removed.count(id)) continue;
    it->second.push_back(row.first);
    if (row.second) removed.insert(id);
  }
  return tracks;
}

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / (name + "." + std::to_string(::getpid()));
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(Playback, AFileStreamedInChunksReadsAsItsTextAndAsThePlainReading) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const std::string text = awkward_playback_csv(seed, 60, 500);
    ASSERT_GT(text.size(), std::size_t{10} << 16) << "must span many chunks";
    const auto path = write_temp("vomcts_stream_playback.csv", text);
    const auto from_file = load_playback(path.string());
    const auto from_text = parse_playback(text, path.string());
    std::set<int> removed;
    const auto plain = plain_tracks(text, removed);
    ASSERT_FALSE(plain.empty());
    EXPECT_EQ(from_file->positions, plain) << "seed " << seed;
    EXPECT_EQ(from_text->positions, plain) << "seed " << seed;
    EXPECT_EQ(from_file->removed_after_last_row, removed);
    EXPECT_EQ(from_text->removed_after_last_row, removed);
    EXPECT_EQ(from_file->steps, 500);
    EXPECT_EQ(from_text->steps, 500);
    std::filesystem::remove(path);
  }
}

TEST(Playback, ErrorsInAStreamedFileNameTheirLine) {
  // Rows far apart (different chunks): the message names the second listing.
  std::string text = "step,id,x,y\n";
  for (int t = 0; t < 8000; ++t) text += detail::concat(t, ",", 1, ",5.000001,5.000002\n");
  text += "7,1,4,4\n";
  const int second_line = 1 + 8000 + 1;  // the header, 8000 rows, then this one
  const auto path = write_temp("vomcts_dup_playback.csv", text);
  try {
    load_playback(path.string());
    ADD_FAILURE() << "duplicate accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              detail::concat(path.string(), ":", second_line, ": obstacle 1 listed twice at step 7"));
  }
  // A row after a removal, and a malformed row near the end.
  std::ofstream(path, std::ios::binary) << text.substr(0, text.size() - 8) << "8000,1,5,5,1\n8001,1,5,5\n";
  try {
    load_playback(path.string());
    ADD_FAILURE() << "row after removal accepted";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), detail::concat(path.string(), ":", 8003,
                                                    ": obstacle 1 listed at step 8001 after its removal at step 8000"));
  }
  std::ofstream(path, std::ios::binary) << text.substr(0, text.size() - 8) << "8000,1,5,x";
  try {
    load_playback(path.string());
    ADD_FAILURE() << "bad row accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(detail::concat(path.string(), ":", 8002, ": expected step,id,x,y")),
              std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Playback, APipeIsReadOnceAsText) {
  // A pipe cannot be read twice: its text is held (within the same limit).
  const std::string text = awkward_playback_csv(4, 20, 200);
  const auto fifo = std::filesystem::temp_directory_path() / ("vomcts_playback_fifo." + std::to_string(::getpid()));
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << text; });
  const auto from_pipe = load_playback(fifo.string());
  writer.join();
  std::filesystem::remove(fifo);
  EXPECT_EQ(from_pipe->positions, parse_playback(text, "x.csv")->positions);
}

}  // namespace
}  // namespace vomcts

namespace vomcts {
namespace {

std::string scenario_error(const std::string& yaml) {
  try {
    parse_scenario(yaml, "s.yaml", ".");
  } catch (const Error& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(DeclaredSpeed, KnownSpeedsAboveMaxSpeedAreErrors) {
  const std::string e = scenario_error(
      "map: {width: 100, height: 10}\nrobot: {start: [20, 5], goal: [90, 5]}\nobstacles:\n"
      "  - {position: [5, 5], radius: 0.2, max_speed: 0.2, behaviour: {type: linear, velocity: [30, 0]}}\n");
  EXPECT_NE(e.find("s.yaml:4:48: obstacles[0].max_speed: obstacle 0 (linear) moves at up to 30 m/s, "
                   "above its declared max_speed 0.2"),
            std::string::npos)
      << e;
  EXPECT_NE(scenario_error("obstacles:\n  - {position: [5, 5], max_speed: 0.1, behaviour: {type: waypoints, "
                           "speed: 0.15, points: [[6, 6]]}}\n")
                .find("(waypoints) moves at up to 0.15 m/s"),
            std::string::npos);
  // trefoil.yaml's 0.42 holds; 0.3 does not (the step displacement at dt 1 reaches 0.3476 m).
  EXPECT_NE(scenario_error("obstacles:\n  - {position: [5, 5], max_speed: 0.3, behaviour: trefoil}\n")
                .find("(trefoil) moves at up to 0.3475"),
            std::string::npos);
  EXPECT_EQ(scenario_error("obstacles:\n  - {position: [5, 5], max_speed: 0.42, behaviour: trefoil}\n"), "(loaded)");
}

TEST(DeclaredSpeed, FromDataAndWarnAreTheWaysOut) {
  const Scenario s = parse_scenario(
      "obstacles:\n  - {position: [5, 5], max_speed: from_data, behaviour: {type: linear, velocity: [0.3, 0.4]}}\n"
      "  - {count: 2, max_speed: from_data, behaviour: {type: waypoints, speed: 0.25, points: [[6, 6]]}}\n"
      "  - {position: [7, 7], max_speed: 0.1, speed_check: warn, behaviour: {type: linear, velocity: [0.3, 0]}}\n",
      "s.yaml", ".");
  EXPECT_DOUBLE_EQ(s.obstacles.at(0).max_speed, 0.5);
  EXPECT_DOUBLE_EQ(s.groups.at(0).max_speed, 0.25);
  EXPECT_DOUBLE_EQ(s.obstacles.at(1).max_speed, 0.1);
  EXPECT_NE(scenario_error("obstacles:\n  - {position: [5, 5], max_speed: from_data, behaviour: intention}\n")
                .find("from_data needs a behaviour whose speed is known"),
            std::string::npos);
}

TEST(DeclaredSpeed, RobotStartOnAnObstacleIsAnError) {
  const std::string e = scenario_error(
      "robot: {start: [1, 1], goal: [9, 9]}\nobstacles:\n  - {position: [1.2, 1], behaviour: static}\n");
  EXPECT_NE(e.find("s.yaml:3:16: obstacles[0].position: obstacle 0 overlaps the robot's start 1, 1"),
            std::string::npos)
      << e;
  EXPECT_EQ(scenario_error("robot: {start: [1, 1], goal: [9, 9]}\nobstacles:\n  - {position: [1.6, 1], behaviour: static}\n"),
            "(loaded)");
}

}  // namespace
}  // namespace vomcts
