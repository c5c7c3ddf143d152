// libFuzzer target: the playback CSV reader (step,id,x,y lines). Any input
// must either parse or throw vomcts::Error; what parses must be consistent.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto p = vomcts::parse_playback(text, "fuzz.csv");
    bool ok = !p->positions.empty();
    for (const auto& [id, track] : p->positions)
      ok = ok && id >= 0 && !track.empty() && static_cast<int>(track.size()) <= p->steps;
    if (!ok) {
      std::fprintf(stderr, "fuzz_playback: inconsistent PlaybackData\n");
      std::abort();
    }
  } catch (const vomcts::Error&) {
    // The expected way to reject an input.
  }
  return 0;
}
