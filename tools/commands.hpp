#pragma once
// Each `vomcts` sub-command lives in its own tools/cmd_*.cpp and adds itself
// to the app through one of these functions, listed once in main.cpp.
#include <CLI/CLI.hpp>
#include <functional>

namespace vomcts::cli {

/// A command's action, run after parsing; returns the process exit code.
using Action = std::function<int()>;

/// Registers the sub-command on `app`; sets `chosen` when it is selected.
using Registrar = void (*)(CLI::App& app, Action& chosen);

void add_planners_command(CLI::App& app, Action& chosen);
void add_check_command(CLI::App& app, Action& chosen);
void add_run_command(CLI::App& app, Action& chosen);
void add_replay_command(CLI::App& app, Action& chosen);
void add_export_obstacles_command(CLI::App& app, Action& chosen);
void add_render_command(CLI::App& app, Action& chosen);
void add_test_command(CLI::App& app, Action& chosen);
void add_sweep_command(CLI::App& app, Action& chosen);
void add_merge_command(CLI::App& app, Action& chosen);
void add_report_command(CLI::App& app, Action& chosen);
void add_compare_command(CLI::App& app, Action& chosen);
void add_view_command(CLI::App& app, Action& chosen);

}  // namespace vomcts::cli
