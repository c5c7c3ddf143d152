// `vomcts planners`: lists every planner and its parameters.
#include <iostream>

#include "planners/registry.hpp"
#include "plugin/loader.hpp"
#include "tools/run_setup.hpp"
#include "tools/commands.hpp"

namespace vomcts::cli {

void add_planners_command(CLI::App& app, Action& chosen) {
  static std::vector<std::string> plugins;
  auto* cmd = app.add_subcommand("planners", "List planners and their parameters");
  add_plugin_option(*cmd, plugins);
  cmd->callback([&chosen] {
    chosen = [] {
      load_plugins(plugins);
      for (const PlannerInfo& info : planner_registry()) {
        std::cout << info.name << ": " << info.doc;
        if (!info.plugin_file.empty())
          std::cout << " [plugin " << info.plugin_file << ", " << info.plugin_hash << "]";
        std::cout << "\n";
        for (const ParamSpec& p : info.params) {
          std::cout << "  " << p.name << " (" << param_type_name(p.type) << ", default "
                    << p.default_value;
          if (p.type == ParamType::real || p.type == ParamType::integer)
            std::cout << ", range [" << format_real(p.min) << ", " << format_real(p.max) << "]";
          if (p.type == ParamType::choice) {
            std::cout << ", one of";
            for (const auto& c : p.choices) std::cout << " " << c;
          }
          std::cout << "): " << p.doc << "\n";
        }
      }
      return 0;
    };
  });
}

}  // namespace vomcts::cli
