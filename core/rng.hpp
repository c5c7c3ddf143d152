#pragma once
// Seeded, platform-independent random numbers.
//
// Every draw comes from raw 64-bit words of SplitMix64, turned into doubles by
// taking the top 53 bits, so the same seed gives the same numbers with any
// compiler and standard library (std:: distributions differ between them).
// Independent streams are derived from (seed, episode, purpose) by hashing, so
// obstacle motion never depends on how many numbers a planner drew.
#include <cstdint>
#include <string_view>

namespace vomcts {

__extension__ using uint128 = unsigned __int128;  // GCC/Clang; __extension__ silences -Wpedantic

/// One SplitMix64 finaliser round: a bijective 64-bit mixer.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// FNV-1a over a string, for naming streams ("obstacles", "planner", ...).
constexpr std::uint64_t hash_name(std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// Seed of the stream for (seed, purpose, index): e.g. (episode seed, "planner", step).
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::string_view purpose,
                                    std::uint64_t index = 0) {
  return mix64(mix64(seed ^ 0x9e3779b97f4a7c15ULL) ^ mix64(hash_name(purpose)) ^
               mix64(index + 0x632be59bd9b4e019ULL));
}

/// SplitMix64 generator. Cheap to copy; construct one per stream.
class Rng {
 public:
  explicit constexpr Rng(std::uint64_t seed = 0) : state_(seed) {}

  constexpr std::uint64_t next_u64() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return mix64(state_);
  }
  /// Uniform in [0, 1), 53 random bits.
  constexpr double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0 (Lemire's multiply-shift, bias < 2^-64 * n).
  std::uint64_t below(std::uint64_t n) {
    return static_cast<std::uint64_t>((static_cast<uint128>(next_u64()) * n) >> 64);
  }
  constexpr bool bernoulli(double p) { return uniform() < p; }

  constexpr std::uint64_t state() const { return state_; }

 private:
  std::uint64_t state_;
};

}  // namespace vomcts
