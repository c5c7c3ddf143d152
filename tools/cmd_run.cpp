// `vomcts run SCENARIO`: one episode, a one-line summary, optionally a record.
#include <iostream>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "planners/registry.hpp"
#include "plugin/loader.hpp"
#include "sim/episode.hpp"
#include "sim/scenario_override.hpp"
#include "tools/commands.hpp"
#include "tools/render_flags.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

namespace {
struct RunArgs {
  std::string scenario;
  std::string planner;
  std::vector<std::string> sets;
  std::vector<std::string> overrides;
  std::vector<std::string> plugins;
  std::vector<std::string> metric_settings;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out;
  int max_steps = 0;
  RenderFlags render;
};
}  // namespace

void add_run_command(CLI::App& app, Action& chosen) {
  static RunArgs args;
  auto* cmd = app.add_subcommand("run", "Run one episode and print a one-line summary");
  cmd->add_option("scenario", args.scenario, "scenario YAML file")->required();
  cmd->add_option("--planner", args.planner, "planner name (see `vomcts planners`)");
  cmd->add_option("--set", args.sets, "planner parameter, name=value (repeatable)");
  cmd->add_option("--override", args.overrides,
                  "YAML map merged into the scenario, as a sweep's overrides: are, e.g. "
                  "'{episode: {max_steps: 50}}' (repeatable, in order; docs/experiments.md)");
  add_plugin_option(*cmd, args.plugins);
  cmd->add_option("--metric", args.metric_settings,
                  "metric threshold, name=value, over the scenario's `metrics:` (repeatable; docs/metrics.md)");
  cmd->add_option("--seed", args.seed, "episode seed (default: the scenario's)")
      ->transform(decimal_in(0, kMaxSeed))
      ->each([](const std::string&) { args.seed_given = true; });
  cmd->add_option("--out", args.out, "write the episode record (JSON) here")->check(non_empty_path());
  cmd->add_option("--max-steps", args.max_steps, "override the scenario's step limit")
      ->transform(decimal_in(1, limits::kEpisodeSteps));
  add_render_flags(*cmd, args.render);
  cmd->callback([&chosen] {
    chosen = [] {
      load_plugins(args.plugins);
      Scenario scenario = load_overridden_scenario(args.scenario, args.overrides);
      for (const std::string& a : args.metric_settings) apply_metric_assignment(scenario.metrics, a, "--metric");
      // Every output path is checked before the episode runs: a bad one
      // costs no episode and leaves no file.
      check_outputs(scenario_inputs(args.scenario, scenario),
                    {{"--out", args.out}, {"--gif", args.render.gif}, {"--frames", args.render.frames, true}});
      const PlannerChoice choice = resolve_planner(scenario, args.planner, args.sets);
      auto planner = make_planner(choice.name, choice.params);
      RenderOutputs render(args.render);
      RunOptions options;
      options.planner_name = choice.name;
      options.planner_params = choice.params;
      options.seed = args.seed_given ? args.seed : scenario.episode.seed;
      options.max_steps = args.max_steps;
      options.on_step = render.observer();  // each frame drawn as its step completes
      // Steps (~0.5 KB each with 40 obstacles, more with contacts) are kept
      // only for an output that writes them: the summary needs none.
      options.keep_steps = !args.out.empty() || args.render.wanted();
      const EpisodeRecord record = run_episode(scenario, *planner, options);
      // All outputs or none: a failing frame leaves a pre-existing --out as it was.
      OutputSet out;
      if (!args.out.empty()) out.stage(args.out, record_text(record));
      render.stage(record, out);
      out.commit();
      render.report();
      std::cout << one_line_summary(record) << "\n";
      return 0;
    };
  });
}

}  // namespace vomcts::cli
