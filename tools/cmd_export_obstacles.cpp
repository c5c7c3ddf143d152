// `vomcts export-obstacles RECORD.json --csv OUT.csv`: a record's obstacle
// motion as a playback CSV (docs/scenarios.md), to replay the episode with the
// same obstacles: same seed and planner, obstacles replaced by the playback
// entry printed, and the outcome and episode hash come back.
#include <iostream>

#include "core/error.hpp"
#include "core/params.hpp"
#include "sim/atomic_file.hpp"
#include "sim/obstacle_export.hpp"
#include "sim/record.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

void add_export_obstacles_command(CLI::App& app, Action& chosen) {
  auto* cmd = app.add_subcommand("export-obstacles",
                                 "Write a record's obstacle motion as a playback CSV (replays the episode)");
  struct Args {
    std::string record;
    std::string csv;
    bool no_verify = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("record", args->record, "Episode record (JSON, from `vomcts run --out`)")
      ->required()
      ->type_name("RECORD.json");
  cmd->add_option("--csv", args->csv, "write the playback CSV (step,id,x,y,removed) here")
      ->required()
      ->check(non_empty_path())
      ->type_name("OUT.csv");
  cmd->add_flag("--no-verify", args->no_verify,
                "skip the checks of the record's hash, step order and unique obstacle ids");
  cmd->callback([&chosen, args] {
    chosen = [args] {
      // The output is checked before the record is read: a bad one costs nothing.
      check_outputs({args->record}, {{"--csv", args->csv}});
      const EpisodeRecord record = read_record(args->record);
      PlaybackExport out;
      try {
        if (!args->no_verify) verify_record(record);  // a replay must give back this record's hash
        out = export_playback(record);
      } catch (const Error& e) {
        throw Error(detail::concat(args->record, ": ", e.what()));
      }
      write_file_atomically(args->csv, out.csv);
      std::cout << "wrote " << args->csv << ": " << out.obstacles << " obstacles over " << out.steps
                << " steps, " << out.removals << " removed at a step end (with their last move)\n";
      if (out.radius && out.max_speed)
        std::cout << "replay with the same scenario, seed " << record.seed << " and planner " << record.planner
                  << ", obstacles: [{playback: " << args->csv << ", radius: " << format_real(*out.radius)
                  << ", max_speed: " << format_real(*out.max_speed) << "}]\n";
      else
        std::cerr << "vomcts: note: the obstacles differ in radius or max_speed; one playback entry gives all "
                     "its obstacles one of each, so split the CSV by id to replay them exactly\n";
      if (out.removals_without_last_move > 0)
        std::cerr << "vomcts: warning: " << args->record
                  << " was written before records kept removed obstacles' last positions (steps[].removed): "
                  << out.removals_without_last_move
                  << " obstacles disappear in it, and whether each moved in its last step is unknown: in the "
                     "CSV they vanish at the start of that step, so a replay can differ where the robot met one "
                     "during it\n";
      return 0;
    };
  });
}

}  // namespace vomcts::cli
