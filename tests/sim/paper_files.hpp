#pragma once
// Where tests find the reference's obstacle files (REFERENCE.md §2). They are
// not in the repository: the paper folder sits beside the checkout
// (../shared/paper/obstacles), or two levels up from a worktree under wt/.
// A clone without it skips the tests that need it:
//   const std::string dir = test::paper_obstacles_dir();
//   if (dir.empty()) GTEST_SKIP() << test::paper_obstacles_missing();
// A folder that is there but incomplete is a failure, for the tests to assert.
#include <cstdio>
#include <filesystem>
#include <string>

namespace vomcts::test {

/// The folders looked for, relative to the source tree, in order.
inline constexpr const char* kPaperObstacleFolders[] = {"/../shared/paper/obstacles",
                                                        "/../../shared/paper/obstacles"};

/// The first of kPaperObstacleFolders that exists, or "" when none does.
inline std::string paper_obstacles_dir() {
  for (const char* up : kPaperObstacleFolders) {
    const std::string dir = std::string(VOMCTS_SOURCE_DIR) + up;
    if (std::filesystem::is_directory(dir)) return dir;
  }
  return "";
}

/// Why a test skips: the folders looked for.
inline std::string paper_obstacles_missing() {
  std::string out = "the reference's obstacle files are not here: looked for";
  const char* sep = " ";
  for (const char* up : kPaperObstacleFolders) {
    out += sep + std::string(VOMCTS_SOURCE_DIR) + up;
    sep = " and ";
  }
  return out;
}

/// "obs_NN.csv" in the reference's numbering.
inline std::string paper_obstacles_file(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "obs_%02d.csv", index);
  return name;
}

}  // namespace vomcts::test
