// `vomcts replay RECORD.json --gif out.gif [--frames DIR] [--overlay ...]`:
// renders a saved episode record without re-running anything.
#include "core/error.hpp"
#include "sim/record.hpp"
#include "tools/commands.hpp"
#include "tools/render_flags.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

void add_replay_command(CLI::App& app, Action& chosen) {
  auto* cmd = app.add_subcommand("replay", "Render a saved episode record to a GIF and/or PNG frames");
  struct Args {
    std::string record;
    RenderFlags render;
    bool no_verify = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("record", args->record, "Episode record (JSON, from `vomcts run --out`)")
      ->required()
      ->type_name("RECORD.json");
  add_render_flags(*cmd, args->render);
  cmd->add_flag("--no-verify", args->no_verify,
                "skip the checks of the record's hash, step order and unique obstacle ids");
  cmd->callback([&chosen, args] {
    chosen = [args] {
      VOMCTS_CHECK(args->render.wanted(), "replay: nothing to write: give --gif PATH and/or --frames DIR");
      check_outputs({args->record}, {{"--gif", args->render.gif}, {"--frames", args->render.frames, true}});
      RenderOutputs render(args->render);
      const EpisodeRecord record = read_record(args->record);
      // Errors from here on come from the record's content: they name it.
      try {
        if (!args->no_verify) verify_record(record);
        render.write(record);
      } catch (const Error& e) {
        throw Error(args->record + ": " + e.what());
      }
      return 0;
    };
  });
}

}  // namespace vomcts::cli
