#pragma once
// Shared by the commands: CLI validators, the output guard, the version
// text and escaping. Which planner an episode runs is sim/planner_choice.hpp.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/limits.hpp"
#include "core/params.hpp"
#include "core/planner.hpp"
#include "sim/episode.hpp"
#include "sim/expectation.hpp"
#include "sim/planner_choice.hpp"
#include "sim/scenario.hpp"

namespace vomcts::cli {

/// Adds `--plugin PATH` (repeatable) to `cmd`: planner plugins to load
/// (load_plugins) before the command looks up any planner.
void add_plugin_option(CLI::App& cmd, std::vector<std::string>& paths);

/// "vomcts 0.2.0 (commit 0123456789ab)", the commit only in a build from a
/// git checkout ("+dirty" when tracked files differed from it).
std::string version_text();

/// Accepts only a plain decimal integer in [lo, hi]. Put it on every integer
/// option: CLI11 2.1 itself reads "-5" into an unsigned option by wrapping,
/// saturates on overflow and reads "010" as octal.
CLI::Validator decimal_in(std::int64_t lo, std::int64_t hi);

/// `text` made safe to print as one line: control characters (a newline in
/// a quoted YAML value, bytes of a binary file) become \n, \r, \t or \xNN,
/// and very long text is cut (an error quoting a megabyte of input).
std::string one_line(const std::string& text);

/// Fails (vomcts::Error naming `flag` and the path) unless `path` can be
/// written as a file: its folder exists, is a folder and is writable, and
/// `path` is not itself a folder. For checking every output before an
/// episode runs, so a bad one costs nothing and leaves nothing.
void check_output_file(const std::string& flag, const std::string& path);
/// Whether two output paths name the same file (after making them absolute
/// and following links), so that one would overwrite the other.
bool same_file_path(const std::string& a, const std::string& b);
/// The same for a folder that is created when missing (with its parents):
/// `path` is a folder or absent, and its nearest existing ancestor a
/// writable folder.
void check_output_folder(const std::string& flag, const std::string& path);

/// One output of a command: the flag that named it, its path, and whether it
/// is a folder (created when missing) or a file (replaced whole).
struct OutputPath {
  std::string flag;
  std::string path;
  bool folder = false;
};

/// The output guard every command calls once, before any work: each output
/// is writable (check_output_file / check_output_folder), none is one of
/// `inputs` (the same file by device and inode, so a link or "./x" does not
/// get around it), and no two outputs name the same file. Outputs with an
/// empty path are skipped: the option was not given (non_empty_path() makes
/// `--out ""` an error at parse time).
void check_outputs(const std::vector<std::string>& inputs, const std::vector<OutputPath>& outputs);

/// Put on every path option: `--out ""` is an error, not "no output".
CLI::Validator non_empty_path();

/// The files a scenario reads: the scenario and its playback CSVs.
std::vector<std::string> scenario_inputs(const std::string& path, const Scenario& scenario);

/// Largest seed, as in scenario files (episode.seed, expect.seed).
inline constexpr std::int64_t kMaxSeed = limits::kMaxSeed;

/// "success steps=93 return=-3.212 plan_mean=0.41ms plan_max=0.9ms hash=..."
std::string one_line_summary(const EpisodeRecord& record);

}  // namespace vomcts::cli
