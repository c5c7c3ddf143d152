// libFuzzer target: a plugin's planner declaration as the loader checks it
// before registering (plugin_planner_problem). The input is split on NUL
// into the planner's name, its doc, then per parameter: name, type (its first
// byte picks real / int / bool / choice), default, doc and, for a choice,
// its choices separated by '|'. A declaration that is accepted must be usable
// as vomcts uses it: Params built from it, and `--set NAME=DEFAULT` of every
// parameter (what a sweep grid and the CLI do) must work.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/params.hpp"
#include "core/planner.hpp"
#include "plugin/loader.hpp"

namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out(1);
  for (const char c : text) {
    if (c == sep) out.emplace_back();
    else out.back() += c;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> parts = split(std::string(reinterpret_cast<const char*>(data), size), '\0');
  vomcts::PlannerInfo info;
  info.name = parts[0];
  info.doc = parts.size() > 1 ? parts[1] : "";
  info.make = [](const vomcts::Params&) -> std::unique_ptr<vomcts::Planner> { return nullptr; };
  for (std::size_t i = 2; i + 3 < parts.size() && info.params.size() < 16; i += 4) {
    vomcts::ParamSpec spec;
    spec.name = parts[i];
    const int type = parts[i + 1].empty() ? 0 : static_cast<unsigned char>(parts[i + 1][0]) % 4;
    spec.type = type == 0 ? vomcts::ParamType::real
                : type == 1 ? vomcts::ParamType::integer
                : type == 2 ? vomcts::ParamType::boolean
                            : vomcts::ParamType::choice;
    spec.default_value = parts[i + 2];
    spec.doc = parts[i + 3];
    if (spec.type == vomcts::ParamType::choice) spec.choices = split(parts[i + 3], '|');
    info.params.push_back(std::move(spec));
  }
  if (!vomcts::plugin_planner_problem(info).empty()) return 0;
  try {
    vomcts::Params params(info.params);
    for (const vomcts::ParamSpec& spec : info.params) params.set_assignment(spec.name + "=" + spec.default_value);
  } catch (const vomcts::Error& e) {
    std::fprintf(stderr, "fuzz_plugin_decl: an accepted declaration cannot be set: %s\n", e.what());
    std::abort();
  }
  return 0;
}
