// `vomcts view RECORD.json [B.json] [--out PAGE.html]`: an episode (or two of
// one scenario and seed, side by side) as one self-contained HTML page that
// opens offline in a browser (docs/viewer.md). `vomcts view SCENARIO.yaml
// [--seed N]`: the authoring preview, the obstacles' scripted motion around a
// robot that stands at its start. Every input is read and checked before the
// page exists: a bad one is an error, never a page.
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "render/web/viewer_data.hpp"
#include "sim/atomic_file.hpp"
#include "sim/episode.hpp"
#include "sim/record.hpp"
#include "sim/world.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

namespace {

/// PAGE.html beside the first record: "r.json" -> "r.html", two records
/// "a.json b.json" -> "a_vs_b.html".
std::string default_page_path(const std::vector<std::string>& records) {
  namespace fs = std::filesystem;
  const fs::path first(records.front());
  std::string stem = first.stem().string();
  if (records.size() > 1) stem += "_vs_" + fs::path(records[1]).stem().string();
  return (first.parent_path() / (stem + ".html")).string();
}

bool is_scenario_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

/// The scenario's obstacles moving for episode.max_steps steps (or until none
/// is left) while the robot stands at its start: every step the stop command
/// of its model. Contacts with the standing robot are kept (they show where
/// an obstacle crosses the start) and end nothing.
EpisodeRecord scripted_motion(const Scenario& scenario, std::uint64_t seed) {
  EpisodeRecord r = initial_record(scenario, seed);
  r.planner = "(preview: the robot stands at its start)";
  World world(scenario, seed);
  const Kinematics model = scenario.robot.limits.model;
  const vomcts::Action stop = command_of(model, 0.0, model == Kinematics::heading_jump ? world.robot().heading : 0.0);
  for (int k = 0; k < scenario.episode.max_steps && !world.obstacles().empty(); ++k) {
    StepRecord s;
    s.step = k;
    s.time = k * r.world.dt;
    WorldStepResult result = world.step(stop);
    s.action = result.executed;
    s.robot = world.robot();
    s.obstacles = world.obstacles();
    s.removed = std::move(result.removed);
    s.contacts = std::move(result.contacts);
    s.warnings = std::move(result.warnings);
    r.steps.push_back(std::move(s));
  }
  r.summary.outcome = Outcome::timeout;
  r.summary.steps = static_cast<int>(r.steps.size());
  r.summary.hash = episode_hash(r);
  return r;
}

}  // namespace

void add_view_command(CLI::App& app, Action& chosen) {
  auto* cmd = app.add_subcommand(
      "view", "Write a record (or two of one scenario and seed, or a scenario preview) as an interactive HTML page");
  struct Args {
    std::vector<std::string> records;
    std::string out;
    bool no_verify = false;
    std::uint64_t seed = 0;
    bool seed_given = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("records", args->records,
                  "one episode record (JSON, from `vomcts run --out`), two of one scenario and seed to "
                  "compare, or a scenario (.yaml) to preview its obstacles' motion")
      ->required()
      ->expected(1, 2)
      ->type_name("RECORD.json [B.json] | SCENARIO.yaml");
  cmd->add_option("--seed", args->seed, "with a scenario: the seed that places its obstacles (default: the scenario's)")
      ->transform(decimal_in(0, kMaxSeed))
      ->each([args](const std::string&) { args->seed_given = true; });
  cmd->add_option("--out", args->out, "the page to write (default: beside the first record, .html)")
      ->type_name("PAGE.html")
      ->check(non_empty_path());
  cmd->add_flag("--no-verify", args->no_verify,
                "skip the checks of each record's hash, step order and unique obstacle ids");
  cmd->callback([&chosen, args] {
    chosen = [args] {
      const std::string out = args->out.empty() ? default_page_path(args->records) : args->out;
      if (is_scenario_file(args->records.front())) {
        VOMCTS_CHECK(args->records.size() == 1, "view: a scenario is previewed alone (give one .yaml file)");
        const Scenario scenario = load_checked_scenario(args->records.front());
        check_outputs(scenario_inputs(args->records.front(), scenario), {{"--out", out}});
        const std::uint64_t seed = args->seed_given ? args->seed : scenario.episode.seed;
        const EpisodeRecord motion = scripted_motion(scenario, seed);
        const std::string page = web::page_html({{"kind", "preview"},
                                                 {"generator", version_text()},
                                                 {"episodes", {web::episode_data(motion, args->records.front())}}});
        write_file_atomically(out, page);
        std::cout << "wrote " << out << " (" << page.size() << " bytes; " << motion.steps.size()
                  << " steps of scripted motion, seed " << seed << ")\n";
        return 0;
      }
      VOMCTS_CHECK(!args->seed_given, "view: --seed is for a scenario preview; a record has its seed");
      VOMCTS_CHECK(args->records.size() == 1 || !is_scenario_file(args->records[1]),
                   "view: a scenario is previewed alone (give one .yaml file)");
      check_outputs(args->records, {{"--out", out}});
      std::vector<EpisodeRecord> records;
      for (const std::string& path : args->records) {
        records.push_back(read_record(path));
        // Errors from here on come from the record's content: they name it.
        try {
          if (!args->no_verify) verify_record(records.back());
          web::check_viewable(records.back());
        } catch (const Error& e) {
          throw Error(path + ": " + e.what());
        }
      }
      const nlohmann::json data =
          records.size() == 1
              ? nlohmann::json{{"kind", "replay"},
                               {"generator", version_text()},
                               {"episodes", {web::episode_data(records[0], args->records[0])}}}
              : web::compare_data(records[0], args->records[0], records[1], args->records[1], version_text());
      const std::string page = web::page_html(data);
      write_file_atomically(out, page);
      std::cout << "wrote " << out << " (" << page.size() << " bytes";
      if (records.size() == 2) {
        const auto& d = data["first_difference"];
        std::cout << (d.is_null() ? "; the episodes are identical" : "; first difference at frame " + d.dump());
      }
      std::cout << ")\n";
      return 0;
    };
  });
}

}  // namespace vomcts::cli
