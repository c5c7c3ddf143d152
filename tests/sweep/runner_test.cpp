// The runner: results independent of the thread count, resume after a kill
// mid-write, shards merged equal to one run, and the guards around a folder.
#include "sweep/runner.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "sim/atomic_file.hpp"
#include "sim/record.hpp"
#include "sweep/merge.hpp"
#include "sweep/summary.hpp"
#include "sweep_fixture.hpp"

namespace vomcts {
namespace {

using test::ScratchDir;

/// summary.csv of DIR without the columns that measure wall time.
std::string summary_without_timings(const std::string& dir) {
  const auto groups = summarize_rows(read_rows_for_report(dir), read_sweep_info(dir));
  std::istringstream in(summary_csv(groups, read_sweep_info(dir)));
  std::string out, line;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string c; std::getline(fields, c, ',');) cells.push_back(c);
    if (keep.empty())
      for (const std::string& c : cells)
        keep.push_back(c.rfind("plan_time", 0) != 0 && c.rfind("planning_time", 0) != 0);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (keep.at(i)) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

SweepStats run(const std::string& spec_text, const std::string& out, int jobs, int shard = 1,
               int shards = 1) {
  SweepOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.shard_index = shard;
  o.shard_count = shards;
  o.progress = false;
  return run_sweep(parse_sweep(spec_text, "tiny.yaml", "."), o);
}

TEST(SweepRunner, SummaryDoesNotDependOnTheNumberOfThreads) {
  ScratchDir dir("jobs");
  const SweepStats one = run(test::tiny_spec(), dir / "j1", 1);
  const SweepStats two = run(test::tiny_spec(), dir / "j2", 2);
  EXPECT_EQ(one.ran, 12);
  EXPECT_EQ(two.ran, 12);
  const auto rows = test::results_of(dir / "j1");
  ASSERT_EQ(rows.size(), 12u);
  EXPECT_EQ(rows, test::results_of(dir / "j2"));
  const std::string s1 = summary_without_timings(dir / "j1");
  EXPECT_EQ(s1, summary_without_timings(dir / "j2"));
  // The summary is not trivially constant: seeds gave different outcomes.
  std::set<std::string> returns;
  for (const auto& r : rows) returns.insert(r["discounted_return"].dump());
  EXPECT_GE(returns.size(), 4u);
}

TEST(SweepRunner, RowsCarryTheCellAndTheEpisode) {
  ScratchDir dir("rows");
  run(test::tiny_spec(), dir / "out", 2);
  const RowsFile f = read_rows(dir / "out/episodes.jsonl");
  ASSERT_EQ(f.rows.size(), 12u);
  for (const auto& r : f.rows) {
    EXPECT_EQ(r["planning_ns"].size(), r["steps"].get<std::size_t>()) << r["key"];
    EXPECT_EQ(r["hash"].get<std::string>().size(), 16u);
    EXPECT_TRUE(r.contains("params") && r.contains("grid") && r.contains("config"));
    EXPECT_FALSE(r.contains("record"));
    if (r["planner"] == "mcts") {
      EXPECT_LE(r["steps"].get<int>(), 60);
    }
  }
}

TEST(SweepRunner, ResumeAfterKillMidWriteGivesExactlyTheUninterruptedRows) {
  ScratchDir dir("resume");
  test::write_text(dir / "tiny.yaml", test::tiny_spec());
  run(test::tiny_spec(), dir / "whole", 2);
  const std::string cmd = dir / "tiny.yaml" + " --out " + dir / "cut" + " --jobs 2";
  // The hook writes 5 rows, half of the 6th, and exits as kill -9 would leave it.
  ASSERT_EQ(test::run_cli("sweep " + cmd + " --test-abort-after 5"), 137);
  const RowsFile torn = read_rows(dir / "cut/episodes.jsonl");
  EXPECT_TRUE(torn.torn_tail);
  EXPECT_EQ(torn.rows.size(), 5u);
  ASSERT_EQ(test::run_cli("sweep " + cmd), 0);
  const RowsFile resumed = read_rows(dir / "cut/episodes.jsonl");
  EXPECT_FALSE(resumed.torn_tail);
  EXPECT_EQ(resumed.rows.size(), 12u);  // no row lost, none twice
  EXPECT_EQ(test::results_of(dir / "cut"), test::results_of(dir / "whole"));
  // A second resume has nothing left to do and changes nothing.
  const std::string before = read_text_file(dir / "cut/episodes.jsonl");
  ASSERT_EQ(test::run_cli("sweep " + cmd), 0);
  EXPECT_EQ(read_text_file(dir / "cut/episodes.jsonl"), before);
}

TEST(SweepRunner, ATruncatedLastLineIsRedone) {
  ScratchDir dir("truncated");
  run(test::tiny_spec(), dir / "whole", 1);
  run(test::tiny_spec(), dir / "cut", 1);
  // Cut the file in the middle of its last line (a torn write, e.g. power loss).
  const std::string path = dir / "cut/episodes.jsonl";
  std::string text = read_text_file(path);
  const std::size_t last_start = text.rfind('\n', text.size() - 2) + 1;
  const std::string lost_key =
      nlohmann::json::parse(text.substr(last_start))["key"].get<std::string>();
  test::write_text(path, text.substr(0, last_start + (text.size() - last_start) / 3));
  EXPECT_TRUE(read_rows(path).torn_tail);
  const SweepStats s = run(test::tiny_spec(), dir / "cut", 2);
  EXPECT_TRUE(s.torn_tail_redone);
  EXPECT_EQ(s.ran, 1);
  EXPECT_EQ(s.already_done, 11);
  EXPECT_EQ(test::results_of(dir / "cut"), test::results_of(dir / "whole"));
  EXPECT_NE(read_text_file(path).find(lost_key), std::string::npos);
}

TEST(SweepRunner, TwoShardsMergedEqualTheUnshardedRun) {
  ScratchDir dir("shards");
  test::write_text(dir / "tiny.yaml", test::tiny_spec());
  run(test::tiny_spec(), dir / "whole", 2);
  for (int i = 1; i <= 2; ++i)
    ASSERT_EQ(test::run_cli("sweep " + dir / "tiny.yaml" + " --out " + dir / ("s" + std::to_string(i)) +
                            " --jobs 1 --shard " + std::to_string(i) + "/2"),
              0);
  EXPECT_EQ(read_rows(dir / "s1/episodes.jsonl").rows.size(), 6u);
  EXPECT_EQ(read_rows(dir / "s2/episodes.jsonl").rows.size(), 6u);
  ASSERT_EQ(test::run_cli("merge " + dir / "s1" + " " + dir / "s2" + " --out " + dir / "merged"), 0);
  EXPECT_EQ(test::results_of(dir / "merged"), test::results_of(dir / "whole"));
  EXPECT_EQ(summary_without_timings(dir / "merged"), summary_without_timings(dir / "whole"));
  // Merging again (a shard listed twice, or OUT among the inputs) adds nothing.
  const MergeStats again = merge_runs({dir / "s1", dir / "s2", dir / "merged"}, dir / "merged");
  EXPECT_EQ(again.rows, 12);
  EXPECT_EQ(again.duplicates, 12);
}

/// Every file below `dir`, with its bytes: what a failed merge must not change.
std::map<std::string, std::string> tree_of(const std::string& dir) {
  std::map<std::string, std::string> files;
  if (!std::filesystem::exists(dir)) return files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    files[e.path().string()] = e.is_regular_file() ? read_text_file(e.path().string()) : "(dir)";
  return files;
}

/// One complete episodes.jsonl line (what report needs), with `extra`
/// fields ("\"record\":...") appended.
std::string row(const std::string& key, const std::string& config, const std::string& extra = "",
                const std::string& outcome = "timeout") {
  return "{\"key\":\"" + key + "\",\"config\":\"" + config +
         "\",\"scenario\":\"s\",\"planner\":\"p\",\"outcome\":\"" + outcome +
         "\",\"steps\":3,\"collided_while_moving\":false,\"any_collision\":false,"
         "\"discounted_return\":-1.0,\"contacts\":0,\"contacts_missed_by_step_end\":0" +
         (extra.empty() ? "" : "," + extra) + "}\n";
}

TEST(SweepMerge, AFailedMergeLeavesNoTrace) {
  ScratchDir dir("merge_fail");
  std::filesystem::create_directories(dir / "a/records");
  std::filesystem::create_directories(dir / "b");
  test::write_text(dir / "a/episodes.jsonl", row("s/p/-/1", "c1", "\"record\":\"records/one.json\""));
  test::write_text(dir / "a/records/one.json", "{}");
  test::write_text(dir / "a/sweep.json", "{\"name\":\"x\"}");
  auto expect_fails_untouched = [&](const std::vector<std::string>& inputs, const std::string& out,
                                    const std::string& says) {
    const auto before = tree_of(out);
    try {
      merge_runs(inputs, out);
      FAIL() << "expected an error saying " << says;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
    EXPECT_EQ(tree_of(out), before) << says;
  };
  // A bad line in the middle of an input (not a torn tail).
  test::write_text(dir / "b/episodes.jsonl", row("s/p/-/2", "c") + "not json\n" + row("s/p/-/3", "c"));
  expect_fails_untouched({dir / "a", dir / "b"}, dir / "new1", "b/episodes.jsonl:2");
  EXPECT_FALSE(std::filesystem::exists(dir / "new1"));
  // A row report would refuse (an outcome that does not exist).
  test::write_text(dir / "b/episodes.jsonl", row("s/p/-/2", "c", "", "bogus"));
  expect_fails_untouched({dir / "a", dir / "b"}, dir / "new1", "unknown outcome 'bogus'");
  EXPECT_FALSE(std::filesystem::exists(dir / "new1"));
  // Folders of different specs.
  test::write_text(dir / "b/episodes.jsonl", row("s/p/-/2", "c"));
  test::write_text(dir / "b/sweep.json", "{\"name\":\"y\"}");
  expect_fails_untouched({dir / "a", dir / "b"}, dir / "new2", "differs from the other folders");
  EXPECT_FALSE(std::filesystem::exists(dir / "new2"));
  // The same cell with other settings, into an OUT that already holds rows:
  // OUT keeps its bytes and gains no record file.
  std::filesystem::remove(dir / "b/sweep.json");
  test::write_text(dir / "b/episodes.jsonl", row("s/p/-/1", "c2"));
  ASSERT_NO_THROW(merge_runs({dir / "b"}, dir / "out"));
  test::write_text(dir / "b/episodes.jsonl", row("s/p/-/9", "c"));
  expect_fails_untouched({dir / "b", dir / "a"}, dir / "out", "other settings");
  EXPECT_FALSE(std::filesystem::exists(dir / "out/records/one.json"));
  // A row whose record file is missing.
  std::filesystem::remove(dir / "a/records/one.json");
  expect_fails_untouched({dir / "a"}, dir / "new3", "records/one.json not found");
  EXPECT_FALSE(std::filesystem::exists(dir / "new3"));
}

TEST(SweepRunner, RefusesToResumeACellRunWithOtherSettings) {
  ScratchDir dir("settings");
  run(test::tiny_spec(), dir / "out", 2);
  std::string changed = test::tiny_spec();
  changed.replace(changed.find("max_steps: 60"), 13, "max_steps: 61");
  try {
    run(changed, dir / "out", 2);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("paper/mcts/simulations="), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("other settings"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_rows(dir / "out/episodes.jsonl").rows.size(), 12u);  // untouched
}

TEST(SweepRunner, RefusesToCountAnUnfinishedRowDone) {
  // The right key and config, but not a finished episode's row (a hand-made
  // line, or one an editor cut): resume must not skip its cell silently.
  ScratchDir dir("unfinished");
  run(test::tiny_spec(), dir / "out", 2);
  RowsFile rows = read_rows(dir / "out/episodes.jsonl");
  ASSERT_FALSE(rows.rows.empty());
  for (const char* field : {"hash", "outcome", "planning_ns"}) {
    std::string text;
    for (std::size_t i = 0; i < rows.rows.size(); ++i) {
      nlohmann::json r = rows.rows[i];
      if (i == 3) r.erase(field);
      text += r.dump() + "\n";
    }
    test::write_text(dir / "out/episodes.jsonl", text);
    try {
      run(test::tiny_spec(), dir / "out", 2);
      FAIL() << "expected an error for a row without " << field;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("episodes.jsonl:4: cell "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::string("field '") + field + "' missing"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(read_text_file(dir / "out/episodes.jsonl"), text);  // untouched
  }
}

TEST(SweepRunner, OneWriterPerFolder) {
  ScratchDir dir("lock");
  RowAppender first(dir / "episodes.jsonl");
  EXPECT_THROW(RowAppender second(dir / "episodes.jsonl"), Error);
  try {
    run(test::tiny_spec(), dir.path().string(), 1);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another vomcts process"), std::string::npos) << e.what();
  }
}

TEST(SweepRunner, KeptRecordsMatchTheirRows) {
  ScratchDir dir("records");
  run(test::tiny_spec() + "records: true\n", dir / "out", 2);
  const RowsFile f = read_rows(dir / "out/episodes.jsonl");
  ASSERT_EQ(f.rows.size(), 12u);
  for (const auto& r : f.rows) {
    ASSERT_TRUE(r.contains("record")) << r["key"];
    const EpisodeRecord rec = read_record(dir / ("out/" + r["record"].get<std::string>()));
    EXPECT_EQ(hash_hex(rec.summary.hash), r["hash"].get<std::string>());
    EXPECT_EQ(hash_hex(episode_hash(rec)), r["hash"].get<std::string>());
    EXPECT_EQ(rec.seed, r["seed"].get<std::uint64_t>());
    EXPECT_EQ(static_cast<int>(rec.steps.size()), r["steps"].get<int>());
  }
}

TEST(SweepRunner, RowsMatchVomctsRunOfTheSameCell) {
  // A row is reproducible alone: `vomcts run` with the cell's planner, params
  // and seed gives the same episode hash.
  ScratchDir dir("rerun");
  run(test::tiny_spec(), dir / "out", 2);
  for (const auto& r : read_rows(dir / "out/episodes.jsonl").rows) {
    if (r["key"] != "paper/mcts/simulations=10/2") continue;
    ASSERT_EQ(test::run_cli("run " + test::paper_scenario() +
                            " --planner mcts --set simulations=10 --seed 2 --max-steps 60 --out " +
                            dir / "one.json"),
              0);
    EXPECT_EQ(hash_hex(read_record(dir / "one.json").summary.hash), r["hash"].get<std::string>());
    return;
  }
  FAIL() << "cell not found";
}

}  // namespace
}  // namespace vomcts
