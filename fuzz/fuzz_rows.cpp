// libFuzzer target: sweep rows (episodes.jsonl) as `report`, `merge` and
// `compare` read them: parse_rows, then the report's aggregation, the
// failed/missing count, the comparable form merge and tests use. Any input
// must be read or throw vomcts::Error (never a json::exception, a crash or a
// sanitizer report).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "sweep/results.hpp"
#include "sweep/summary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vomcts::RowsFile f = vomcts::parse_rows(text, "fuzz.jsonl");
    if (f.rows.size() != f.lines.size() || f.valid_bytes > text.size()) {
      std::fprintf(stderr, "fuzz_rows: inconsistent RowsFile\n");
      std::abort();
    }
    const auto groups = vomcts::summarize_rows(f.rows, vomcts::SweepInfo{});
    (void)vomcts::summary_csv(groups, vomcts::SweepInfo{});
    nlohmann::json expected = nlohmann::json::object();
    for (const nlohmann::json& r : f.rows) expected[vomcts::key_group(r["key"].get<std::string>())] = 2;
    (void)vomcts::group_gaps(expected, f.rows);
    (void)vomcts::comparable_rows(f.rows);
  } catch (const vomcts::Error&) {
    // The expected way to reject an input.
  }
  return 0;
}
