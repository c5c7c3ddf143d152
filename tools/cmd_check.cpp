// `vomcts check SCENARIO...`: validates scenario files (and places their
// obstacles for the default seed, which catches unplaceable groups).
#include <iostream>

#include "core/error.hpp"
#include "plugin/loader.hpp"
#include "sim/scenario.hpp"
#include "sim/expectation.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

void add_check_command(CLI::App& app, Action& chosen) {
  auto* cmd = app.add_subcommand("check", "Validate scenario files");
  static std::vector<std::string> files;
  static std::vector<std::string> plugins;
  cmd->add_option("scenarios", files, "scenario YAML files")->required();
  add_plugin_option(*cmd, plugins);
  cmd->callback([&chosen] {
    chosen = [] {
      load_plugins(plugins);  // a scenario's planner: may name a plugin's planner
      int bad = 0;
      for (const std::string& f : files) {
        try {
          const RegressionFile file = load_regression_file(f);
          const Scenario& s = file.scenario;
          check_planner_blocks(s, file.cases);
          const auto obstacles = resolve_obstacles(s, s.episode.seed);
          std::cout << f << ": ok (" << obstacles.size() << " obstacles, "
                    << s.interior_walls.size() << " interior walls)\n";
        } catch (const Error& e) {
          std::cerr << "vomcts: error: " << one_line(e.what()) << "\n";
          ++bad;
        }
      }
      return bad == 0 ? 0 : 1;
    };
  });
}

}  // namespace vomcts::cli
