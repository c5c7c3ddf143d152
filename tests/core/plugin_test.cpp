// The plugin ABI (core/plugin.hpp): the version rule is enforced here, and the
// handshake's frozen layout and plugin-side refusal are checked.
#include "core/plugin.hpp"

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <utility>

namespace vomcts {
namespace {

std::string hex(std::uint64_t v) {
  char text[19];
  std::snprintf(text, sizeof text, "0x%016llx", static_cast<unsigned long long>(v));
  return text;
}

// The fingerprint each ABI version has on x86-64 with libstdc++. When a struct
// crossing the plugin boundary changes, plugin_abi_fingerprint() changes and
// this fails: bump kPluginAbiVersion and add the new line (docs/sdk.md).
TEST(PluginAbi, EveryLayoutChangeBumpsTheVersion) {
#if defined(__x86_64__) && defined(__GLIBCXX__) && !defined(_GLIBCXX_DEBUG)
  constexpr std::pair<std::uint32_t, std::uint64_t> kRecorded[] = {
      {1, 0x36f8739ddbdaf7f4ULL},
      {2, 0x24443c648a028ec3ULL},  // issue 13: Action carries the kinematic model, ProblemSpec its limits
      {3, 0x8ff63345b094a2e2ULL},  // PlanStats::scalars became StatScalars (typed keys, no silent reads)
      {4, 0x057924745a0fc895ULL},  // Snapshot::episode_seed (the seed naming the episode, for every planner)
  };
  const std::uint64_t now = plugin_abi_fingerprint();
  bool listed = false;
  for (const auto& [version, fingerprint] : kRecorded) {
    if (version != kPluginAbiVersion) continue;
    listed = true;
    EXPECT_EQ(hex(fingerprint), hex(now))
        << "a struct crossing the plugin boundary changed layout: bump kPluginAbiVersion in "
           "core/plugin.hpp and record {"
        << kPluginAbiVersion + 1 << ", " << hex(now) << "} here";
  }
  EXPECT_TRUE(listed) << "record {" << kPluginAbiVersion << ", " << hex(now) << "ULL} above";
#else
  GTEST_SKIP() << "fingerprints are recorded for x86-64 libstdc++ only";
#endif
}

TEST(PluginAbi, FingerprintIsACompileTimeConstant) {
  static_assert(plugin_abi_fingerprint() != 0);
  // The version is part of it: the same layouts under another version differ.
  EXPECT_NE(detail::abi_mix(0xcbf29ce484222325ULL, kPluginAbiVersion),
            detail::abi_mix(0xcbf29ce484222325ULL, kPluginAbiVersion + 1));
}

// Any vomcts reads any plugin's answer: these offsets never change.
TEST(PluginAbi, HandshakeLayoutIsFrozen) {
  static_assert(offsetof(VomctsPluginHandshake, host_abi_version) == 0);
  static_assert(offsetof(VomctsPluginHandshake, plugin_abi_version) == 4);
  static_assert(offsetof(VomctsPluginHandshake, host_fingerprint) == 8);
  static_assert(offsetof(VomctsPluginHandshake, plugin_fingerprint) == 16);
  static_assert(offsetof(VomctsPluginHandshake, plugin_version) == 24);
  static_assert(offsetof(VomctsPluginHandshake, registrar) == 32);
  static_assert(offsetof(VomctsPluginHandshake, registered) == 40);
  static_assert(sizeof(VomctsPluginHandshake) == 48);
  SUCCEED();
}

void add_one(PluginRegistrar& r) {
  PlannerInfo info;
  info.name = "one";
  r.add(info);
}
void throws(PluginRegistrar&) { throw std::runtime_error("no"); }

TEST(PluginAbi, PluginSideAnswersAndRegistersOnlyOnAMatch) {
  PluginRegistrar registrar;
  VomctsPluginHandshake h{};
  h.host_abi_version = kPluginAbiVersion;
  h.host_fingerprint = plugin_abi_fingerprint() ^ 1;  // another layout
  h.registrar = &registrar;
  detail::plugin_handshake(&h, &add_one);
  EXPECT_EQ(h.plugin_abi_version, kPluginAbiVersion);
  EXPECT_EQ(h.plugin_fingerprint, plugin_abi_fingerprint());
  EXPECT_STREQ(h.plugin_version, kVersion);
  EXPECT_EQ(h.registered, 0);
  EXPECT_TRUE(registrar.planners().empty());

  h.host_fingerprint = plugin_abi_fingerprint();
  detail::plugin_handshake(&h, &add_one);
  EXPECT_EQ(h.registered, 1);
  ASSERT_EQ(registrar.planners().size(), 1u);
  EXPECT_EQ(registrar.planners()[0].name, "one");

  PluginRegistrar failing;
  h.registrar = &failing;
  detail::plugin_handshake(&h, &throws);
  EXPECT_EQ(failing.error, "no");
}

}  // namespace
}  // namespace vomcts
