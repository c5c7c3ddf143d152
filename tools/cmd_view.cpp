// `vomcts view RECORD.json [B.json] [--out PAGE.html]`: an episode (or two of
// one scenario and seed, side by side) as one self-contained HTML page that
// opens offline in a browser (docs/viewer.md). Every record is read and
// checked before the page exists: a bad one is an error, never a page.
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "render/web/viewer_data.hpp"
#include "sim/atomic_file.hpp"
#include "sim/record.hpp"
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

}  // namespace

void add_view_command(CLI::App& app, Action& chosen) {
  auto* cmd = app.add_subcommand(
      "view", "Write an episode record (or two of one scenario and seed) as an interactive HTML replay");
  struct Args {
    std::vector<std::string> records;
    std::string out;
    bool no_verify = false;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("records", args->records,
                  "one episode record (JSON, from `vomcts run --out`), or two of one scenario and seed to compare")
      ->required()
      ->expected(1, 2)
      ->type_name("RECORD.json [B.json]");
  cmd->add_option("--out", args->out, "the page to write (default: beside the first record, .html)")
      ->type_name("PAGE.html")
      ->check(non_empty_path());
  cmd->add_flag("--no-verify", args->no_verify,
                "skip the checks of each record's hash, step order and unique obstacle ids");
  cmd->callback([&chosen, args] {
    chosen = [args] {
      const std::string out = args->out.empty() ? default_page_path(args->records) : args->out;
      check_outputs(args->records, {{"--out", out}});
      std::vector<EpisodeRecord> records;
      nlohmann::json episodes = nlohmann::json::array();
      for (const std::string& path : args->records) {
        records.push_back(read_record(path));
        // Errors from here on come from the record's content: they name it.
        try {
          if (!args->no_verify) verify_record(records.back());
          episodes.push_back(web::episode_data(records.back(), path));
        } catch (const Error& e) {
          throw Error(path + ": " + e.what());
        }
      }
      nlohmann::json data = {{"kind", records.size() == 1 ? "replay" : "compare"},
                             {"generator", version_text()},
                             {"episodes", episodes}};
      if (records.size() == 2) {
        web::check_comparable(records[0], args->records[0], records[1], args->records[1]);
        const auto difference = web::first_difference(records[0], records[1]);
        data["first_difference"] = difference ? nlohmann::json(*difference) : nlohmann::json(nullptr);
      }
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
