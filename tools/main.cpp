// vomcts: the command line. Errors print one line to stderr and exit non-zero.
#include <csignal>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"

int main(int argc, char** argv) {
  using namespace vomcts::cli;
  // A file-size limit (ulimit -f) must fail the write (EFBIG), so the error
  // path removes what was written, instead of killing the process mid-file.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"vomcts: online motion planning among moving obstacles (MCTS + Velocity Obstacles)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text());
  Action chosen;
  for (Registrar add : {add_planners_command, add_check_command, add_run_command,
                        add_replay_command, add_export_obstacles_command, add_render_command,
                        add_test_command, add_sweep_command, add_merge_command, add_report_command,
                        add_compare_command, add_view_command})
    add(app, chosen);
  // CLI11 answers an unknown first word with "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->get_name() == argv[1];
    }
    if (!known) {
      std::cerr << "vomcts: error: unknown command '" << one_line(argv[1]) << "' (commands: " << names
                << "; see vomcts --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other error (CLI11's own exit() adds a second).
    std::cerr << "vomcts: error: " << one_line(e.what()) << " (see vomcts --help)\n";
    return 2;  // a usage error (CLI11's own codes, 105 and up, read like a crash to scripts)
  }
  try {
    return chosen ? chosen() : 2;
  } catch (const vomcts::Error& e) {
    std::cerr << "vomcts: error: " << one_line(e.what()) << "\n";
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // "PATH: reason" like our own errors, not the library's "filesystem error: status: ... [PATH]".
    std::string paths = e.path1().string();
    if (!e.path2().empty()) paths += " -> " + e.path2().string();
    std::cerr << "vomcts: error: " << one_line(paths.empty() ? "(empty path)" : paths) << ": "
              << e.code().message() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "vomcts: error: " << one_line(e.what()) << "\n";
    return 1;
  }
}
