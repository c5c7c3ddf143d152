#include "tools/run_setup.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <optional>

#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "core/params.hpp"
#include "sim/atomic_file.hpp"

namespace vomcts::cli {

void add_plugin_option(CLI::App& cmd, std::vector<std::string>& paths) {
  cmd.add_option("--plugin", paths,
                 "planner plugin to load, a shared library (repeatable; docs/sdk.md)");
}

CLI::Validator decimal_in(std::int64_t lo, std::int64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const auto v = parse_integer(text);
        if (v && *v >= lo && *v <= hi && text.find_first_not_of("-0123456789") == std::string::npos) {
          text = std::to_string(*v);  // "010" is ten, not CLI11's octal eight
          return "";
        }
        return detail::concat("'", text, "' is not a decimal integer in [", lo, ", ", hi, "]");
      },
      detail::concat("INT in [", lo, ", ", hi, "]"));
}

namespace {

/// `folder` (or, with `nearest`, its nearest existing ancestor) must be an
/// existing, writable folder.
void check_writable_folder(const std::string& flag, const std::string& path,
                           std::filesystem::path folder, bool nearest) {
  namespace fs = std::filesystem;
  if (folder.empty()) folder = ".";
  std::error_code ec;
  while (nearest && !fs::exists(folder, ec)) {
    fs::path up = folder.parent_path();
    if (up.empty()) up = ".";
    if (up == folder) break;
    folder = up;
  }
  VOMCTS_CHECK(fs::exists(folder, ec), flag, " ", path, ": cannot write: folder ",
               folder.string(), " does not exist");
  VOMCTS_CHECK(fs::is_directory(folder, ec), flag, " ", path, ": cannot write: ", folder.string(),
               " is not a folder");
  VOMCTS_CHECK(::access(folder.c_str(), W_OK) == 0, flag, " ", path, ": cannot write: folder ",
               folder.string(), " is not writable");
}

}  // namespace

void check_output_file(const std::string& flag, const std::string& path) {
  namespace fs = std::filesystem;
  std::string target;
  try {
    target = replaceable_output(path);
  } catch (const Error& e) {
    throw Error(detail::concat(flag, " ", e.what()));
  }
  check_writable_folder(flag, path, fs::path(target).parent_path(), false);
}

bool same_file_path(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ea, eb;
  const fs::path pa = fs::weakly_canonical(fs::absolute(a), ea);
  const fs::path pb = fs::weakly_canonical(fs::absolute(b), eb);
  return !ea && !eb && pa == pb;
}

void check_output_folder(const std::string& flag, const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  VOMCTS_CHECK(!fs::exists(path, ec) || fs::is_directory(path, ec), flag, " ", path,
               ": cannot write: it exists and is not a folder");
  check_writable_folder(flag, path, fs::path(path), true);
}

namespace {

/// (device, inode) of the file `path` names (links followed), if it exists.
std::optional<std::pair<dev_t, ino_t>> file_identity(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  return std::make_pair(st.st_dev, st.st_ino);
}

}  // namespace

void check_outputs(const std::vector<std::string>& inputs, const std::vector<OutputPath>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputPath& o = outputs[i];
    if (o.path.empty()) continue;
    const auto id = file_identity(o.path);
    for (const std::string& in : inputs)
      VOMCTS_CHECK(!id || id != file_identity(in), o.flag, " ", o.path, ": is the input ", in,
                   " (the same file); an output never replaces an input, name another path");
    for (std::size_t j = 0; j < i; ++j) {
      const OutputPath& p = outputs[j];
      if (p.path.empty()) continue;
      VOMCTS_CHECK(!same_file_path(o.path, p.path) && (!id || id != file_identity(p.path)), p.flag,
                   " ", p.path, " and ", o.flag, " ", o.path,
                   " name the same file: one output would overwrite the other");
    }
    if (o.folder) check_output_folder(o.flag, o.path);
    else check_output_file(o.flag, o.path);
  }
}

CLI::Validator non_empty_path() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return text.empty() ? "an empty path (leave the option out for no output)" : "";
      },
      "PATH");
}

std::vector<std::string> scenario_inputs(const std::string& path, const Scenario& scenario) {
  std::vector<std::string> out = {path};
  for (const ObstacleSpec& o : scenario.obstacles)
    if (o.behaviour.playback) out.push_back(o.behaviour.playback->path);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string one_line(const std::string& text) {
  constexpr std::size_t kMax = 2000;
  std::string out;
  for (const char ch : text) {
    if (out.size() >= kMax) {
      out += "... (cut)";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out;
}

std::string one_line_summary(const EpisodeRecord& r) {
  const EpisodeSummary& s = r.summary;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s steps=%d return=%.4f plan_mean=%.3fms plan_max=%.3fms contacts=%d "
                "min_clearance=%.3f hash=%s",
                to_string(s.outcome), s.steps, s.discounted_return, 1e3 * s.mean_planning_time,
                1e3 * s.max_planning_time, s.contacts, s.min_clearance, hash_hex(s.hash).c_str());
  std::string line = buf;
  if (s.collision) {
    const ContactEvent& c = *s.collision;
    std::snprintf(buf, sizeof buf, " hit=%s:%d at_step=%d t=%.2fs moving=%s", 
                  c.kind == BodyKind::wall ? "wall" : "obstacle", c.body_id, c.step, c.time,
                  c.robot_moving ? "yes" : "no");
    line += buf;
  }
  if (s.warnings > 0) line += " warnings=" + std::to_string(s.warnings);
  return r.planner + " " + line;
}

}  // namespace vomcts::cli
