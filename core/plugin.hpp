#pragma once
// The planner plugin ABI (docs/sdk.md). A plugin is a shared library that
// exports one C function, vomcts_plugin_register, written for it by
// VOMCTS_PLUGIN(fn). vomcts calls it with a handshake; the plugin answers
// with the ABI version and layout fingerprint of the headers it was compiled
// against and registers its planners only when both match this vomcts's.
//
// C++ objects cross the boundary by layout (Snapshot, Action, PlanResult,
// Params, PlannerInfo, ...), so a plugin compiled against other headers would
// read garbage. Two guards refuse it before any of them is touched:
//  - kPluginAbiVersion, bumped whenever a struct crossing the boundary
//    changes (tests/core/plugin_test.cpp holds the fingerprint of each
//    version and fails until the bump is made);
//  - plugin_abi_fingerprint(), the sizes and alignments of those structs as
//    the compiler saw them, which catches a forgotten bump and a plugin built
//    with a different standard library or incompatible flags.
//
// A plugin links vomcts::core only.
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/action.hpp"
#include "core/geometry.hpp"
#include "core/params.hpp"
#include "core/planner.hpp"
#include "core/rng.hpp"
#include "core/snapshot.hpp"
#include "core/version.hpp"

namespace vomcts {

/// Bumped whenever a struct crossing the plugin boundary changes.
inline constexpr std::uint32_t kPluginAbiVersion = 4;

namespace detail {
constexpr std::uint64_t abi_mix(std::uint64_t h, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) {
    h ^= (v >> (8 * i)) & 0xffu;
    h *= 0x100000001b3ULL;
  }
  return h;
}
template <typename... T>
constexpr std::uint64_t abi_layout(std::uint64_t h) {
  ((h = abi_mix(abi_mix(h, sizeof(T)), alignof(T))), ...);
  return h;
}
}  // namespace detail

/// FNV-1a 64 over kPluginAbiVersion and the size and alignment of every type
/// a plugin and vomcts exchange, as compiled in the including translation
/// unit. Field-agnostic: it needs no edit when a struct changes, it changes.
constexpr std::uint64_t plugin_abi_fingerprint() {
  return detail::abi_layout<Vec2, Segment, Bounds, Action, ActionSpaceSpec, RewardSpec, RobotState,
                            ObstacleView, ProblemSpec, Snapshot, Rng, ParamSpec, Params,
                            AngleInterval, RootActionStat, PlanStats, PlanResult, PlannerInfo,
                            std::string, std::vector<int>, std::function<void()>,
                            std::unique_ptr<Planner>, std::exception_ptr>(
      detail::abi_mix(0xcbf29ce484222325ULL, kPluginAbiVersion));
}

/// What a plugin's registration function receives: it adds its planners.
/// Names must be new (not a built-in's, not another plugin's).
class PluginRegistrar {
 public:
  void add(PlannerInfo info) { planners_.push_back(std::move(info)); }
  const std::vector<PlannerInfo>& planners() const { return planners_; }
  std::vector<PlannerInfo>& planners() { return planners_; }
  /// Set when the registration function threw (its what()).
  std::string error;

 private:
  std::vector<PlannerInfo> planners_;
};

}  // namespace vomcts

extern "C" {
/// The handshake between vomcts and a plugin. Its layout is frozen (plain C,
/// fixed-width fields, never reordered): any vomcts can read any plugin's
/// answer, which is what lets a mismatch be reported instead of crashing.
struct VomctsPluginHandshake {
  std::uint32_t host_abi_version;    ///< in: the loading vomcts's kPluginAbiVersion
  std::uint32_t plugin_abi_version;  ///< out: the plugin's kPluginAbiVersion
  std::uint64_t host_fingerprint;    ///< in: the loading vomcts's plugin_abi_fingerprint()
  std::uint64_t plugin_fingerprint;  ///< out: the plugin's
  const char* plugin_version;        ///< out: vomcts version the plugin was compiled against
  void* registrar;                   ///< in: a vomcts::PluginRegistrar, touched only on a match
  std::int32_t registered;           ///< out: 1 when the registration function ran
};
/// The one symbol a plugin exports.
using VomctsPluginEntry = void (*)(VomctsPluginHandshake*);
}

namespace vomcts {

inline constexpr const char* kPluginEntrySymbol = "vomcts_plugin_register";

namespace detail {
/// The plugin side of the handshake, compiled into the plugin with the
/// plugin's headers (hence inline, in this header).
inline void plugin_handshake(VomctsPluginHandshake* h, void (*register_fn)(PluginRegistrar&)) {
  h->plugin_abi_version = kPluginAbiVersion;
  h->plugin_fingerprint = plugin_abi_fingerprint();
  h->plugin_version = kVersion;
  h->registered = 0;
  if (h->host_abi_version != kPluginAbiVersion || h->host_fingerprint != plugin_abi_fingerprint())
    return;
  auto& registrar = *static_cast<PluginRegistrar*>(h->registrar);
  try {
    register_fn(registrar);
  } catch (const std::exception& e) {
    registrar.error = e.what();
  } catch (...) {
    registrar.error = "an exception that is not a std::exception";
  }
  h->registered = 1;
}
}  // namespace detail

}  // namespace vomcts

/// Defines the plugin's entry point; `register_fn` is a
/// `void (vomcts::PluginRegistrar&)` that adds the plugin's planners. Once per plugin.
#define VOMCTS_PLUGIN(register_fn)                                                         \
  extern "C" __attribute__((visibility("default"))) void vomcts_plugin_register(          \
      VomctsPluginHandshake* handshake) {                                                  \
    ::vomcts::detail::plugin_handshake(handshake, &(register_fn));                        \
  }
