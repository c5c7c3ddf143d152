// Every command, given a bad input (missing file, directory, unreadable file,
// empty file, binary file, huge file, a device, a huge number), prints one
// error line and exits non-zero; a failed run leaves no partial output file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <map>
#include <cctype>
#include <tuple>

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
    // "  name      description": two spaces, then the name (std::regex trips
    // gcc's -Wmaybe-uninitialized in the sanitizer build).
    if (!in_list || line.rfind("  ", 0) != 0 || line.size() < 3 || !std::islower(static_cast<unsigned char>(line[2])))
      continue;
    out.push_back(line.substr(2, line.find(' ', 2) - 2));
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

/// What a command reads, and the arguments it needs besides that file. A new
/// command must be added here (the test below says so): that is how its
/// handling of bad files gets tested.
enum class Input { none, scenario, record, other };  // other: the error must name the path
struct Use {
  Input input;
  std::string extra;  // "OUT" stands for an output folder that must stay empty
};
const std::map<std::string, Use> kCommands = {
    {"planners", {Input::none, ""}},
    {"check", {Input::scenario, ""}},
    {"run", {Input::scenario, "--planner stop --out OUT/r.json"}},
    {"test", {Input::scenario, ""}},
    {"render", {Input::scenario, "--png OUT/x.png"}},
    {"replay", {Input::record, "--gif OUT/x.gif"}},
    {"export-obstacles", {Input::record, "--csv OUT/x.csv"}},
    {"sweep", {Input::other, "--out OUT/sweep"}},   // a sweep spec
    {"merge", {Input::other, "--out OUT/merged"}},  // sweep folders
    {"report", {Input::other, ""}},                 // a sweep folder
    {"compare", {Input::other, "--baseline a --against b"}},  // a sweep folder
    {"view", {Input::scenario, "--out OUT/x.html"}},  // a record, or a scenario (.yaml) to preview
};

/// Bad files, each with what the error must contain when a scenario reader
/// and when a record reader gets it.
struct BadFile {
  std::string path;
  std::string scenario_phrase;
  std::string record_phrase;
};

struct BadFiles {
  TempDir dir{"cli_inputs"};
  std::vector<BadFile> cases;
  BadFiles() {
    const auto add = [&](const std::string& path, const std::string& scenario, const std::string& record) {
      cases.push_back({path, scenario, record});
    };
    add((dir / "missing.yaml").string(), "missing.yaml: no such file", "missing.yaml: no such file");
    std::filesystem::create_directories(dir / "a_dir");
    // (`test` takes folders: an empty one has no cases, which it says, naming it)
    add((dir / "a_dir").string(), "a_dir", "a_dir: is a directory");
    add(dir.write("empty.yaml", ""), "empty.yaml: (file): empty scenario", "empty.yaml: not JSON");
    std::string binary;
    for (int i = 0; i < 4096; ++i) binary.push_back(static_cast<char>((i * 7919 + 13) % 256));
    add(dir.write("binary.yaml", binary), "binary.yaml:1:2: (encoding)", "binary.yaml: not JSON");
    const std::string huge = dir.write("huge.yaml", "x");
    std::filesystem::resize_file(huge, 100u << 20);  // sparse; over the scenario limit, under the record one
    add(huge, "huge.yaml: too large", "huge.yaml: not JSON");
    add("/dev/zero", "/dev/zero: not a regular file", "/dev/zero: not a regular file");
    add(dir.write("huge_int.yaml", "episode: {max_steps: 99999999999999999999999}\n"),
        "huge_int.yaml:1:22: episode.max_steps: expected an integer", "huge_int.yaml: not JSON");
    add(dir.write("huge_real.yaml", "robot: {start: [1e999, 1]}\n"),
        "huge_real.yaml:1:17: robot.start[0]: expected a finite number", "huge_real.yaml: not JSON");
    add(dir.write("huge_seed.yaml", "expect: {planner: stop, seed: 99999999999999999999}\n"),
        "huge_seed.yaml:1:31: expect.seed", "huge_seed.yaml: not JSON");
    add(dir.write("huge_count.yaml", "obstacles: [{count: 1000000000000}]\n"),
        "huge_count.yaml:1:21: obstacles[0].count", "huge_count.yaml: not JSON");
    add(dir.write("newline_in_value.yaml", "robot: {start: \"a\\nb\"}\n"),
        "newline_in_value.yaml:1:16: robot.start: expected [x, y], got 'a\\nb'", "newline_in_value.yaml: not JSON");
  }
};

TEST(CliInputs, EveryCommandRejectsEveryBadFileWithOneLine) {
  const auto commands = subcommands();
  ASSERT_GE(commands.size(), 4u);  // planners, check, run, test at least
  BadFiles bad;
  TempDir out("cli_inputs_out");
  for (const std::string& cmd : commands) {
    ASSERT_TRUE(kCommands.count(cmd)) << "new command '" << cmd
                                      << "': add it to kCommands (what it reads, what else it needs)";
    const Use& use = kCommands.at(cmd);
    std::string extra = use.extra;
    if (const auto at = extra.find("OUT"); at != std::string::npos) extra.replace(at, 3, out.path().string());
    for (const BadFile& f : bad.cases) {
      const CliResult r = run_vomcts(cmd + " " + f.path + " " + extra);
      const std::string phrase = use.input == Input::none       ? "not expected"
                                 : use.input == Input::scenario ? f.scenario_phrase
                                 : use.input == Input::record   ? f.record_phrase
                                                                : f.path;
      expect_one_line_error(r, cmd + " " + f.path, phrase);
    }
  }
  EXPECT_TRUE(std::filesystem::is_empty(out.path())) << "a failed command left output behind";
}

TEST(CliInputs, HugeNumbersInARecord) {
  TempDir dir("cli_record");
  const std::string rec = (dir / "r.json").string();
  ASSERT_EQ(run_vomcts("run " + std::string(VOMCTS_SOURCE_DIR) +
                       "/scenarios/regression/head_on.yaml --planner straight --out " + rec).exit_code, 0);
  const std::string text = testing_cli::slurp(rec);
  const std::vector<std::tuple<std::string, std::string, std::string>> edits = {
      // header.world.substeps and header.seed (dump(1): one space per level;
      // the header's copy of the scenario has its own, unchecked, fields)
      {"\n   \"substeps\": 20", "\n   \"substeps\": 1e300", "record: header.world: substeps: expected an integer"},
      {"\n   \"substeps\": 20", "\n   \"substeps\": 99999999999999999999", "record: header.world: substeps: expected an integer"},
      {"\n   \"substeps\": 20", "\n   \"substeps\": 1e400", "not JSON"},
      {"\n  \"seed\": 1", "\n  \"seed\": -1", "record: header.seed"},
  };
  for (const auto& [from, to, phrase] : edits) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    const std::string bad = dir.write("bad.json", std::string(text).replace(at, from.size(), to));
    expect_one_line_error(run_vomcts("replay " + bad + " --gif " + (dir / "x.gif").string()), to,
                          bad + ": " + phrase);
    EXPECT_FALSE(std::filesystem::exists(dir / "x.gif"));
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
  // Commands that take a folder (merge, report, compare) meet the unreadable file as
  // the folder's episodes.jsonl.
  const std::filesystem::path folder = dir / "sweep_folder";
  std::filesystem::create_directories(folder);
  const std::string rows = dir.write("sweep_folder/episodes.jsonl", "{\"key\":\"a\"}\n");
  std::filesystem::permissions(rows, std::filesystem::perms::none);
  TempDir out("cli_unreadable_out");
  for (const std::string& cmd : subcommands()) {
    ASSERT_TRUE(kCommands.count(cmd)) << cmd;
    const Use& use = kCommands.at(cmd);
    if (use.input == Input::none) continue;
    const bool takes_folder = cmd == "merge" || cmd == "report" || cmd == "compare";
    std::string extra = use.extra;
    if (const auto at = extra.find("OUT"); at != std::string::npos) extra.replace(at, 3, out.path().string());
    const std::string input = takes_folder ? folder.string() : file;
    expect_one_line_error(run_vomcts(cmd + " " + input + " " + extra, prefix), cmd,
                          (takes_folder ? rows : file) + ": cannot read: Permission denied");
  }
  EXPECT_TRUE(std::filesystem::is_empty(out.path())) << "a failed command left output behind";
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
      {"sweep " + kPaper + " --out /nonexistent/x --jobs 99999999999999999999", "--jobs"},
      {"sweep " + kPaper + " --out /nonexistent/x --jobs 0x10", "--jobs"},
      {"render " + kPaper + " --png /nonexistent/x.png --seed 99999999999999999999", "--seed"},
      {"replay " + kPaper + " --gif /nonexistent/x.gif --delay 99999", "--delay"},
      {"render " + kPaper + " --png /nonexistent/x.png --size 99999999999x64", "--size"},
      {"render " + kPaper + " --png /nonexistent/x.png --size +640x480", "--size"},
      {"render " + kPaper + " --png /nonexistent/x.png --overlay nosuch", "--overlay"},
      {"frobnicate " + kPaper, "unknown command 'frobnicate'"},
      // A name over NAME_MAX: the filesystem's error, as "PATH: reason".
      {"run " + kPaper + " --out /tmp/" + std::string(300, 'a') + ".json", "File name too long"},
      {"run " + kPaper + " --frames /tmp/" + std::string(300, 'a'), std::string(300, 'a') + ": File name too long"},
  };
  for (const auto& [args, needle] : cases) {
    const CliResult r = run_vomcts(args);
    expect_one_line_error(r, args, needle);
    EXPECT_EQ(r.err.find(needle + ": " + needle), std::string::npos) << "flag named twice: " << r.err;
    EXPECT_EQ(r.err.find("filesystem error"), std::string::npos) << "the library's wording: " << r.err;
  }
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
  // (vomcts ignores SIGXFSZ itself: the shell does not have to.)
  r = run_vomcts("run " + kPaper + " --planner straight --out " + out, "ulimit -f 4;");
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

TEST(CliOutputs, DevicesAndPipesAreRefusedAndLinksFollowed) {
  TempDir dir("cli_special_outputs");
  const std::string run = "run " + kPaper + " --planner stop --max-steps 2 --out ";
  // A named pipe stands in for /dev/null: the rename would have swapped it
  // for a regular file (as root, /dev/null itself).
  const std::string fifo = (dir / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0666), 0);
  CliResult r = run_vomcts(run + fifo);
  expect_one_line_error(r, "fifo", "not a regular file");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_TRUE(r.out.empty()) << "the episode ran: " << r.out;
  // A link to a file: the file is replaced, the link stays a link.
  const std::string real = dir.write("real.json", "old");
  const std::string link = (dir / "link.json").string();
  std::filesystem::create_symlink(real, link);
  r = run_vomcts(run + link);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_GT(std::filesystem::file_size(real), 1000u);
  // An empty path is an error (CLI11's), not "no output".
  r = run_vomcts(run + "''");
  expect_one_line_error(r, "empty --out", "--out");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace
}  // namespace vomcts
