// `vomcts compare RUN_DIR --baseline P1 --against P2 [--metric LIST]`: paired
// differences between two planners of a sweep over the seeds both ran
// (sweep/compare.hpp), as a table on stdout and RUN_DIR/compare.csv; with
// --html, RUN_DIR/compare.html linking each seed whose outcome differs to a
// side-by-side page of its two episodes (docs/viewer.md).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"
#include "render/web/viewer_data.hpp"
#include "sim/atomic_file.hpp"
#include "sim/record.hpp"
#include "sweep/compare.hpp"
#include "sweep/results.hpp"
#include "sweep/summary.hpp"
#include "tools/commands.hpp"
#include "tools/run_setup.hpp"

namespace vomcts::cli {

namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void print_group(const PairedGroup& g, const CompareOptions& o) {
  auto point = [](const std::string& p) { return p.empty() ? std::string() : " (" + p + ")"; };
  std::printf("## %s: %s%s vs %s%s, %d paired seeds", g.scenario.c_str(), o.against.c_str(),
              point(g.against_params).c_str(), o.baseline.c_str(), point(g.baseline_params).c_str(), g.pairs);
  if (g.baseline_unpaired || g.against_unpaired)
    std::printf(" (unpaired: %d of %s, %d of %s)", g.baseline_unpaired, o.baseline.c_str(),
                g.against_unpaired, o.against.c_str());
  std::printf("\n\n| metric | n | %s | %s | difference | 95%% interval | McNemar p |\n",
              o.baseline.c_str(), o.against.c_str());
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const PairedMetric& m : g.metrics) {
    const MetricInfo& info = metric_info(m.metric);
    const std::string unit = std::string(info.unit) == "1" ? "" : std::string(" (") + info.unit + ")";
    std::printf("| %s%s | %d | %s | %s | %s | [%s, %s] | %s |\n", info.name, unit.c_str(), m.pairs,
                number(m.baseline_mean).c_str(), number(m.against_mean).c_str(), number(m.difference).c_str(),
                number(m.ci_low).c_str(), number(m.ci_high).c_str(),
                info.kind == MetricKind::binary ? number(m.mcnemar_p).c_str() : "");
  }
  std::printf("\noutcome differs on %zu seeds", g.outcome_changes.size());
  for (std::size_t k = 0; k < g.outcome_changes.size(); ++k) {
    const OutcomeChange& c = g.outcome_changes[k];
    std::printf("%s %llu (%s -> %s)", k ? "," : ":", static_cast<unsigned long long>(c.seed),
                c.baseline.c_str(), c.against.c_str());
  }
  std::printf("\n\n");
}

/// Text made safe inside HTML.
std::string html_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The row of `label` at (scenario, grid point, seed), or nullptr.
const nlohmann::json* find_row(const std::vector<nlohmann::json>& rows, const std::string& label,
                               const std::string& scenario, const std::string& grid, std::uint64_t seed) {
  for (const nlohmann::json& r : rows)
    if (r.value("planner", "") == label && r.value("scenario", "") == scenario && row_grid_key(r) == grid &&
        r.value("seed", std::uint64_t{0}) == seed)
      return &r;
  return nullptr;
}

/// Stages DIR/compare/*.html (one page per seed whose outcome differs, from
/// the two kept records) and DIR/compare.html, the index linking them;
/// returns how many pages. A seed without both records gets the commands
/// that make its page instead. Every record is read and checked first.
int stage_compare_pages(const std::string& dir, const std::vector<nlohmann::json>& rows,
                        const std::vector<PairedGroup>& groups, const CompareOptions& o, OutputSet& out) {
  namespace fs = std::filesystem;
  std::string list;
  int pages = 0;
  for (const PairedGroup& g : groups) {
    for (const OutcomeChange& c : g.outcome_changes) {
      const nlohmann::json* b = find_row(rows, o.baseline, g.scenario, g.baseline_params, c.seed);
      const nlohmann::json* a = find_row(rows, o.against, g.scenario, g.against_params, c.seed);
      std::string name = g.scenario + "~" + o.baseline + "_vs_" + o.against + "~" + g.baseline_params + "~" +
                         g.against_params + "~" + std::to_string(c.seed);
      for (char& ch : name)
        if (ch == '/' || ch == ',' || ch == '=' || ch == ' ') ch = '+';
      std::string item = html_text(g.scenario) + ", seed " + std::to_string(c.seed) + ": " +
                         html_text(o.baseline) + (g.baseline_params.empty() ? "" : " (" + html_text(g.baseline_params) + ")") +
                         " " + html_text(c.baseline) + ", " + html_text(o.against) +
                         (g.against_params.empty() ? "" : " (" + html_text(g.against_params) + ")") + " " +
                         html_text(c.against);
      if (b && a && b->contains("record") && a->contains("record")) {
        const std::string pb = (fs::path(dir) / (*b)["record"].get<std::string>()).string();
        const std::string pa = (fs::path(dir) / (*a)["record"].get<std::string>()).string();
        std::vector<EpisodeRecord> records;
        for (const std::string& path : {pb, pa}) {
          records.push_back(read_record(path));
          try {
            verify_record(records.back());
            web::check_viewable(records.back());
          } catch (const Error& e) {
            throw Error(path + ": " + e.what());
          }
        }
        const std::string page = "compare/" + name + ".html";
        if (pages == 0) out.make_folder((fs::path(dir) / "compare").string());
        out.stage((fs::path(dir) / page).string(),
                  web::page_html(web::compare_data(records[0], pb, records[1], pa, version_text())));
        item = "<a href=\"" + html_text(page) + "\">" + item + "</a>";
        ++pages;
      } else {
        item += "<br>no records kept (<code>records: true</code> in the spec keeps them); make the page with "
                "<code>vomcts view B.json A.json</code> from the two <code>vomcts run</code> commands of these cells";
      }
      list += "<li>" + item + "</li>\n";
    }
  }
  const std::string index = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>vomcts compare: " +
                            html_text(o.against) + " vs " + html_text(o.baseline) +
                            "</title></head>\n<body style=\"font: 14px system-ui, sans-serif\"><h1>" +
                            html_text(o.against) + " vs " + html_text(o.baseline) + ": seeds whose outcome differs</h1>\n<ul id=\"seeds\">\n" +
                            (list.empty() ? "<li>none</li>\n" : list) + "</ul>\n</body></html>\n";
  out.stage((fs::path(dir) / "compare.html").string(), index);
  return pages;
}

}  // namespace

void add_compare_command(CLI::App& app, Action& chosen) {
  struct Args {
    std::string dir;
    CompareOptions options;
    std::string metrics;
    std::string out;
    bool html = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "compare", "Paired comparison of two planners of a sweep over the seeds both ran (compare.csv)");
  cmd->add_option("dir", args->dir, "sweep output folder (holds episodes.jsonl)")->required();
  cmd->add_option("--baseline", args->options.baseline, "planner label to compare against")->required();
  cmd->add_option("--against", args->options.against, "planner label compared with the baseline")->required();
  cmd->add_option("--metric", args->metrics, "metrics, comma-separated (default: all; docs/metrics.md)")
      ->type_name("LIST");
  cmd->add_option("--resamples", args->options.resamples, "bootstrap resamples")
      ->check(decimal_in(100, 10000000))
      ->capture_default_str();
  cmd->add_option("--bootstrap-seed", args->options.seed, "seed of the bootstrap's resampling")
      ->check(decimal_in(0, kMaxSeed))
      ->capture_default_str();
  cmd->add_option("--at", args->options.at,
                  "only grid points with this value, NAME=VALUE, e.g. simulations=100 (repeatable)");
  cmd->add_option("--scenario", args->options.scenario, "only this scenario entry of the sweep");
  cmd->add_option("--out", args->out, "CSV output (default: DIR/compare.csv)");
  cmd->add_flag("--html", args->html,
                "also DIR/compare.html, linking each seed whose outcome differs to a side-by-side page "
                "DIR/compare/*.html of its two kept records (docs/viewer.md)");
  cmd->callback([&chosen, args] {
    chosen = [args] {
      namespace fs = std::filesystem;
      if (!args->metrics.empty()) args->options.metrics = parse_metric_list(args->metrics, "--metric");
      const std::string csv = args->out.empty() ? (fs::path(args->dir) / "compare.csv").string() : args->out;
      const auto rows = read_rows_for_report(args->dir);
      const std::vector<PairedGroup> groups = [&] {
        try {
          return compare_rows(rows, args->options);
        } catch (const Error& e) {
          const std::string what = e.what();
          // Row errors ("row 3 (key): ...") name the file they are in.
          if (what.rfind("row ", 0) == 0) throw Error((fs::path(args->dir) / kEpisodesFile).string() + ": " + what);
          throw;
        }
      }();
      check_output_file("--out", csv);  // before anything is written
      for (const char* input : {kEpisodesFile, kSweepInfoFile, "summary.csv"})
        VOMCTS_CHECK(!same_file_path(csv, (fs::path(args->dir) / input).string()), "--out ", csv,
                     " would replace the sweep's ", input);
      const std::string text = compare_csv(groups, args->options);
      // The pages are made (every record read and checked) before anything is written.
      OutputSet pages;
      const int made = args->html ? stage_compare_pages(args->dir, rows, groups, args->options, pages) : 0;
      for (const PairedGroup& g : groups) print_group(g, args->options);
      write_file_atomically(csv, text);
      pages.commit();
      std::cout << groups.size() << " paired groups -> " << csv << "\n";
      if (args->html)
        std::cout << made << " side-by-side pages -> " << (fs::path(args->dir) / "compare.html").string() << "\n";
      return 0;
    };
  });
}

}  // namespace vomcts::cli
