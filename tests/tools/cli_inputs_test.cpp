// Every command, given a bad input (missing file, directory, unreadable file,
// empty file, binary file, huge file, a device, a huge number), prints one
// error line and exits non-zero; a failed run leaves no partial output file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <regex>
#include <set>

#include "tests/tools/cli.hpp"

namespace vomcts {
namespace {

using testing_cli::count_lines;
using testing_cli::CliResult;
using testing_cli::run_vomcts;
using testing_cli::TempDir;

const std::string kPaper = std::string(VOMCTS_SOURCE_DIR) + "/scenarios/paper.yaml";

/// The sub-commands `vomcts --help` lists: new commands are covered as they come.
std::vector<std::string> subcommands() {
  const CliResult help = run_vomcts("--help");
  std::vector<std::string> out;
  std::istringstream in(help.out);
  std::string line;
  bool in_list = false;
  while (std::getline(in, line)) {
    if (line.rfind("Subcommands:", 0) == 0) {
      in_list = true;
      continue;
    }
    std::smatch m;
    if (in_list && std::regex_match(line, m, std::regex(R"(^  ([a-z][a-z_-]*)\b.*)"))) out.push_back(m[1]);
  }
  return out;
}

/// The one-line error contract: non-zero (and not a crash), one stderr line
/// "vomcts: error: ...", mentioning `needle`.
void expect_one_line_error(const CliResult& r, const std::string& what, const std::string& needle) {
  EXPECT_GE(r.exit_code, 1) << what;
  EXPECT_LT(r.exit_code, 128) << what << ": killed by a signal?\n" << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << what << ":\n" << r.err;
  EXPECT_EQ(r.err.rfind("vomcts: error: ", 0), 0u) << what << ":\n" << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << what << ": expected '" << needle << "' in\n" << r.err;
}

/// Bad files, each with a phrase its error must contain (the path, mostly).
struct BadFiles {
  TempDir dir{"cli_inputs"};
  std::vector<std::pair<std::string, std::string>> cases;  // path, phrase
  BadFiles() {
    cases.push_back({(dir / "missing.yaml").string(), "no such file"});
    std::filesystem::create_directories(dir / "a_dir");
    cases.push_back({(dir / "a_dir").string(), "a_dir"});
    cases.push_back({dir.write("empty.yaml", ""), "empty.yaml"});
    std::string binary;
    for (int i = 0; i < 4096; ++i) binary.push_back(static_cast<char>((i * 7919 + 13) % 256));
    cases.push_back({dir.write("binary.yaml", binary), "binary.yaml"});
    const std::string huge = dir.write("huge.yaml", "x");
    std::filesystem::resize_file(huge, 100u << 20);  // sparse
    cases.push_back({huge, "too large"});
    cases.push_back({"/dev/zero", "/dev/zero: not a regular file"});
    cases.push_back({dir.write("huge_int.yaml", "episode: {max_steps: 99999999999999999999999}\n"),
                     "huge_int.yaml:1:22: episode.max_steps: expected an integer"});
    cases.push_back({dir.write("huge_real.yaml", "robot: {start: [1e999, 1]}\n"),
                     "huge_real.yaml:1:17: robot.start[0]: expected a finite number"});
    cases.push_back({dir.write("huge_seed.yaml", "expect: {planner: stop, seed: 99999999999999999999}\n"),
                     "huge_seed.yaml:1:31: expect.seed"});
    cases.push_back({dir.write("huge_count.yaml", "obstacles: [{count: 1000000000000}]\n"),
                     "huge_count.yaml:1:21: obstacles[0].count"});
    cases.push_back({dir.write("newline_in_value.yaml", "robot: {start: \"a\\nb\"}\n"),
                     "newline_in_value.yaml:1:16: robot.start"});
  }
};

TEST(CliInputs, EveryCommandRejectsEveryBadFileWithOneLine) {
  const auto commands = subcommands();
  ASSERT_GE(commands.size(), 4u);  // planners, check, run, test at least
  BadFiles bad;
  // Commands that refuse to run without an output say so before reading
  // anything; give them one, so the bad input is what they report.
  const TempDir out_dir("cli_inputs_out");
  const std::map<std::string, std::string> outputs = {
      {"replay", " --gif " + (out_dir / "x.gif").string()},
      {"render", " --png " + (out_dir / "x.png").string()},
      {"sweep", " --out " + (out_dir / "sweep").string()},
      {"merge", " --out " + (out_dir / "merged").string()},
  };
  for (const std::string& cmd : commands) {
    for (const auto& [path, phrase] : bad.cases) {
      const auto extra = outputs.find(cmd);
      const CliResult r = run_vomcts(cmd + " " + path + (extra == outputs.end() ? "" : extra->second));
      EXPECT_TRUE(std::filesystem::is_empty(out_dir.path())) << cmd << " " << path << " wrote output";
      // A command that takes no file says so (also one line); the others name the problem.
      const bool takes_file = r.err.find("not expected") == std::string::npos;
      // Commands that read no scenario (records, sweep specs, sweep folders):
      // scenario-level phrases do not apply; their one line must name the path.
      static const std::set<std::string> reads_no_scenario = {"replay", "sweep", "report", "merge"};
      const std::string expected = !takes_file                       ? "not expected"
                                   : reads_no_scenario.count(cmd) != 0 ? path
                                                                      : phrase;
      expect_one_line_error(r, cmd + " " + path, expected);
    }
  }
}

TEST(CliInputs, UnreadableFile) {
  TempDir dir("cli_unreadable");
  const std::string file = dir.write("secret.yaml", "name: secret\n");
  std::filesystem::permissions(file, std::filesystem::perms::none);
  std::string prefix;
  if (::geteuid() == 0) {
    // Root reads anything: drop the capabilities that allow it for the child.
    prefix = "setpriv --bounding-set=-dac_override,-dac_read_search";
    if (run_vomcts("--version", prefix).exit_code != 0)
      GTEST_SKIP() << "running as root and setpriv cannot drop CAP_DAC_OVERRIDE here: "
                      "an unreadable file cannot be made";
  }
  for (const std::string cmd : {"check", "run", "test"})
    expect_one_line_error(run_vomcts(std::string(cmd) + " " + file, prefix), cmd,
                          file + ": cannot read: Permission denied");
}

TEST(CliInputs, HugeAndMalformedNumbersInOptions) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"run " + kPaper + " --seed 99999999999999999999", "--seed"},
      {"run " + kPaper + " --seed -1", "--seed"},
      {"run " + kPaper + " --seed 4611686018427387905", "--seed"},
      {"run " + kPaper + " --max-steps 1e30", "--max-steps"},
      {"run " + kPaper + " --max-steps 0x10", "--max-steps"},
      {"run " + kPaper + " --max-steps 99999999999", "--max-steps"},
      {"run " + kPaper + " --planner straight --set slow_down=99999999999999999999", "slow_down"},
      {"test " + kPaper + " --jobs 99999999999999999999", "--jobs"},
      {"test " + kPaper + " --jobs 0", "--jobs"},
  };
  for (const auto& [args, needle] : cases) expect_one_line_error(run_vomcts(args), args, needle);
}

TEST(CliInputs, LeadingZerosAreDecimalNotOctal) {
  // CLI11 alone reads "010" as 8.
  const auto a = run_vomcts("run " + kPaper + " --planner stop --max-steps 3 --seed 010");
  const auto b = run_vomcts("run " + kPaper + " --planner stop --max-steps 3 --seed 10");
  EXPECT_EQ(a.exit_code, 0) << a.err;
  const auto hash = [](const std::string& line) { return line.substr(line.find("hash=")); };
  EXPECT_EQ(hash(a.out), hash(b.out));
  const auto c = run_vomcts("run " + kPaper + " --planner stop --max-steps 3 --seed 8");
  EXPECT_NE(hash(a.out), hash(c.out));
}

TEST(CliOutputs, FailedRunLeavesNoFile) {
  TempDir dir("cli_outputs");
  const std::string out = (dir / "record.json").string();
  // The run fails before it starts (bad planner parameter) ...
  auto r = run_vomcts("run " + kPaper + " --planner straight --set slow_down=maybe --out " + out);
  expect_one_line_error(r, "bad --set", "slow_down");
  // ... the output folder does not exist ...
  r = run_vomcts("run " + kPaper + " --planner stop --max-steps 2 --out " + (dir / "no/dir/r.json").string());
  expect_one_line_error(r, "missing folder", "cannot write");
  // ... or the disk "fills up" mid-write (the file-size limit makes write() fail with EFBIG).
  r = run_vomcts("run " + kPaper + " --planner straight --out " + out, "trap \"\" XFSZ; ulimit -f 4;");
  expect_one_line_error(r, "file size limit", out + ": write failed");
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir.path()))
    left.push_back(e.path().string());
  EXPECT_TRUE(left.empty()) << left.front();
  // Without the limit the same command writes the whole record.
  r = run_vomcts("run " + kPaper + " --planner straight --out " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(out), 2048u);
}

}  // namespace
}  // namespace vomcts
