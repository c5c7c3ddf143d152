// libFuzzer target: the sweep spec loader (sweep/spec.cpp) with the strict
// YAML reader in front. Any input must load or throw vomcts::Error; a spec
// that loads must respect the cell cap and give every cell a unique key.
// Scenario entries resolve against the shipped scenarios/ folder. Specs that
// name the shared data beside the project (the reference's obstacle files,
// the pedestrian datasets) are left out: loading 100 playback files takes
// seconds per input, and the playback reader has a target of its own.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "sweep/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (text.find("shared/") != std::string::npos) return -1;  // not kept in the corpus
  try {
    const vomcts::Sweep sw = vomcts::parse_sweep(text, "fuzz_spec.yaml", VOMCTS_FUZZ_SCENARIO_DIR);
    if (sw.cells.size() > vomcts::limits::kSweepCells) {
      std::fprintf(stderr, "fuzz_sweep_spec: %zu cells, above the cap\n", sw.cells.size());
      std::abort();
    }
    std::set<std::string> keys;
    for (const vomcts::Cell& c : sw.cells)
      if (!keys.insert(c.key).second) {
        std::fprintf(stderr, "fuzz_sweep_spec: cell key %s twice\n", c.key.c_str());
        std::abort();
      }
    if (!sw.cells.empty()) (void)vomcts::rerun_command(sw.cells.front());
  } catch (const vomcts::Error&) {
    // The expected way to reject an input.
  }
  return 0;
}
