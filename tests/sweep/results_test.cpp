// episodes.jsonl parsing: what counts as a torn tail, and what is damage.
#include "sweep/results.hpp"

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
