// `vomcts render SCENARIO --png out.png [--seed N] [--overlay ...]`: draws a
// scenario's initial state, for authoring scenarios (where is everything?).
#include "plugin/loader.hpp"
#include "sim/episode.hpp"
#include "sim/scenario.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"
#include "tools/render_flags.hpp"

namespace vomcts::cli {

void add_render_command(CLI::App& app, Action& chosen) {
  auto* cmd = app.add_subcommand("render", "Draw a scenario's initial state as a PNG");
  struct Args {
    std::string scenario;
    std::string png;
    std::uint64_t seed = 0;
    bool seed_given = false;
    RenderFlags render;
    std::vector<std::string> plugins;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("scenario", args->scenario, "scenario YAML file")->required();
  cmd->add_option("--png", args->png, "write the picture here")->required()->check(non_empty_path())->type_name("PATH");
  cmd->add_option("--seed", args->seed, "episode seed, which places the obstacles (default: the scenario's)")
      ->transform(decimal_in(0, kMaxSeed))
      ->each([args](const std::string&) { args->seed_given = true; });
  add_render_flags(*cmd, args->render, /*outputs=*/false);
  add_plugin_option(*cmd, args->plugins);
  cmd->callback([&chosen, args] {
    chosen = [args] {
      load_plugins(args->plugins);  // a scenario's planner: may name a plugin's planner
      const Scenario scenario = load_checked_scenario(args->scenario);
      check_outputs(scenario_inputs(args->scenario, scenario), {{"--png", args->png}});
      const std::uint64_t seed = args->seed_given ? args->seed : scenario.episode.seed;
      write_render_png(initial_record(scenario, seed), args->render, args->png);
      return 0;
    };
  });
}

}  // namespace vomcts::cli
