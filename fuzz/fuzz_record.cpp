// libFuzzer target: the episode record reader (`vomcts replay` input). Any
// input must either read or throw vomcts::Error; what reads must write back
// and read again to the same episode hash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "sim/record.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return 0;  // read_record reports these as "not JSON"
  }
  try {
    const vomcts::EpisodeRecord r = vomcts::record_from_json(j);
    const auto again = vomcts::record_from_json(nlohmann::json::parse(
        vomcts::to_json(r).dump(1, ' ', false, nlohmann::json::error_handler_t::replace)));
    if (vomcts::episode_hash(again) != vomcts::episode_hash(r)) {
      std::fprintf(stderr, "fuzz_record: the hash changed over a write and read\n");
      std::abort();
    }
  } catch (const vomcts::Error&) {
    // The expected way to reject an input.
  }
  return 0;
}
