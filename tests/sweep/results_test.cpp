// episodes.jsonl parsing: what counts as a torn tail, and what is damage.
#include "sweep/results.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace vomcts {
namespace {

const std::string kA = R"({"key":"a","x":1})";
const std::string kB = R"({"key":"b","x":2})";

TEST(Rows, WholeLinesParse) {
  const RowsFile f = parse_rows(kA + "\n" + kB + "\n", "e.jsonl");
  ASSERT_EQ(f.rows.size(), 2u);
  EXPECT_EQ(f.rows[1]["key"], "b");
  EXPECT_EQ(f.lines[1], 2);
  EXPECT_FALSE(f.torn_tail);
  EXPECT_EQ(f.valid_bytes, kA.size() + kB.size() + 2);
  EXPECT_TRUE(parse_rows("", "e.jsonl").rows.empty());
}

TEST(Rows, ALastLineCutShortIsATornTail) {
  for (std::size_t cut = 1; cut <= kB.size(); ++cut) {
    // Every prefix of the second line, with or without its newline missing.
    const RowsFile f = parse_rows(kA + "\n" + kB.substr(0, cut), "e.jsonl");
    EXPECT_TRUE(f.torn_tail) << cut;
    ASSERT_EQ(f.rows.size(), 1u) << cut;
    EXPECT_EQ(f.valid_bytes, kA.size() + 1) << cut;
  }
  // A complete line that is not a row, at the end: torn too (cut, then a newline).
  EXPECT_TRUE(parse_rows(kA + "\n{\"ke\n", "e.jsonl").torn_tail);
  EXPECT_TRUE(parse_rows(kA + "\n[1]\n", "e.jsonl").torn_tail);
  EXPECT_TRUE(parse_rows(kA + "\n{\"x\":1}\n", "e.jsonl").torn_tail);  // no key
}

TEST(Rows, DamageBeforeTheLastLineIsAnErrorNamingTheLine) {
  try {
    parse_rows(kA + "\nnot json\n" + kB + "\n", "e.jsonl");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("e.jsonl:2: not a sweep row"), std::string::npos) << e.what();
  }
}

/// A file with `text` in a fresh folder of the test's own.
std::string rows_file(const std::string& text) {
  static int n = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("vomcts_rows_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "episodes.jsonl").string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// read_rows streams the file line by line; it must agree with parse_rows on
// the same text in every case parse_rows distinguishes.
TEST(Rows, ReadingTheFileAgreesWithParsingItsText) {
  std::vector<std::string> texts = {"", kA + "\n" + kB + "\n", kA + "\n{\"ke\n", kA + "\n[1]\n", kA + "\n{\"x\":1}\n"};
  for (std::size_t cut = 1; cut <= kB.size(); ++cut) texts.push_back(kA + "\n" + kB.substr(0, cut));
  // Lines across the reader's 64 KiB chunks, one of them a newline exactly at
  // a chunk's end, with and without a torn tail.
  std::string big;
  for (int i = 0; big.size() < 300000; ++i)
    big += R"({"key":"k)" + std::to_string(i) + R"(","pad":")" + std::string(static_cast<std::size_t>(i * 37 % 5000), 'x') + "\"}\n";
  texts.push_back(big);
  texts.push_back(big + kB.substr(0, 7));
  std::string aligned = R"({"key":"a","pad":")";
  aligned += std::string(65536 - aligned.size() - 3, 'y') + "\"}\n";
  texts.push_back(aligned + kB + "\n");
  texts.push_back(aligned);
  for (const std::string& text : texts) {
    const RowsFile a = parse_rows(text, "e.jsonl");
    const RowsFile b = read_rows(rows_file(text));
    const std::string what = text.substr(0, 40) + "... (" + std::to_string(text.size()) + " bytes)";
    EXPECT_EQ(a.rows, b.rows) << what;
    EXPECT_EQ(a.lines, b.lines) << what;
    EXPECT_EQ(a.valid_bytes, b.valid_bytes) << what;
    EXPECT_EQ(a.torn_tail, b.torn_tail) << what;
  }
  const std::string damaged = rows_file(kA + "\nnot json\n" + kB + "\n");
  try {
    read_rows(damaged);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(damaged + ":2: not a sweep row"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(read_rows(rows_file("") + ".missing").rows.empty());
  EXPECT_THROW(read_rows(std::filesystem::path(rows_file("")).parent_path().string()), Error);
}

// Resume keeps what identifies a row and whether it is finished, in a stub:
// the verdict is the one the whole row gets, the lines and the tail the same.
TEST(Rows, TheIndexKeepsKeyConfigAndTheFinishedVerdict) {
  const std::string finished =
      R"({"key":"s/p/-/1","config":"00ff","seed":1,"outcome":"success","steps":3,"discounted_return":1.5,)"
      R"("undiscounted_return":2,"collision":null,"path_length":0.9,"planning_ns":[5,6,7],"hash":"ab",)"
      R"("metrics":{"spl":0.5},"grid":{}})";
  const std::string unfinished = R"({"key":"s/p/-/2","seed":2,"planning_ns":[1]})";
  const std::string text = finished + "\n" + unfinished + "\n" + kA.substr(0, 5);
  const RowsFile whole = read_rows(rows_file(text));
  const RowIndex index = read_row_index(rows_file(text));
  ASSERT_EQ(index.rows.size(), 2u);
  EXPECT_EQ(index.rows[0].key, "s/p/-/1");
  EXPECT_EQ(index.rows[0].config, "00ff");
  EXPECT_EQ(index.rows[1].config, "");
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(index.rows[i].unfinished, unfinished_row_problem(whole.rows[i])) << i;
    EXPECT_EQ(index.rows[i].line, whole.lines[i]) << i;
  }
  EXPECT_EQ(index.rows[0].unfinished, "");
  EXPECT_EQ(index.rows[1].unfinished, "field 'outcome' missing");
  EXPECT_TRUE(index.torn_tail);
  EXPECT_EQ(index.valid_bytes, whole.valid_bytes);
  EXPECT_TRUE(read_row_index(rows_file("") + ".missing").rows.empty());
}

TEST(Rows, WholeRowsRefuseAFieldOfTheWrongTypeNamingFileAndLine) {
  // What report, merge and compare read (read_rows) is type-checked; resume's
  // index (read_row_index) only marks such a row unfinished.
  const std::string path = rows_file(kA + "\n" + R"({"key":"s/p/-/2","seed":2,"planning_ns":"x"})" + "\n");
  try {
    read_rows(path);
    ADD_FAILURE() << "read_rows accepted planning_ns \"x\"";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2: field 'planning_ns' has the wrong type"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_row_index(path).rows.size(), 2u);
}

TEST(Rows, ComparableRowsDropTimingsAndSortByKey) {
  const RowsFile f = parse_rows(R"({"key":"z","mean_planning_time":1,"planning_ns":[5],"steps":3})"
                                "\n" + kA + "\n", "e.jsonl");
  const auto rows = comparable_rows(f.rows);
  EXPECT_EQ(rows[0]["key"], "a");
  EXPECT_FALSE(rows[1].contains("mean_planning_time"));
  EXPECT_FALSE(rows[1].contains("planning_ns"));
  EXPECT_EQ(rows[1]["steps"], 3);
}

}  // namespace
}  // namespace vomcts
