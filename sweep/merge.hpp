#pragma once
// `vomcts merge DIR... --out OUT`: shard outputs into one folder.
#include <string>
#include <vector>

namespace vomcts {

struct MergeStats {
  int rows = 0;        ///< rows in OUT/episodes.jsonl
  int duplicates = 0;  ///< same key and config in more than one input: kept once
  int torn_tails = 0;  ///< inputs whose last line was torn (left out)
};

/// Concatenates the inputs' episodes.jsonl (OUT's own rows first, when it
/// has some) keeping one row per key, copies their record files, and writes
/// OUT/episodes.jsonl and OUT/sweep.json atomically. Throws vomcts::Error when
/// two inputs hold one key with different settings, or their sweep.json differ.
MergeStats merge_runs(const std::vector<std::string>& inputs, const std::string& out);

}  // namespace vomcts
