#pragma once
// `vomcts compare`: paired comparisons of two planners of one sweep over the
// cells both ran (same scenario, same seed, hence the same obstacles), per
// metric of docs/metrics.md: the mean paired difference with a seeded
// bootstrap 95% interval, McNemar's exact test for binary outcomes, and the
// seeds where the episode outcome differs.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/metrics.hpp"

namespace vomcts {

struct CompareOptions {
  std::string baseline;           ///< planner label (the sweep's)
  std::string against;            ///< planner label
  std::vector<MetricId> metrics;  ///< empty: every metric
  int resamples = 10000;          ///< bootstrap resamples
  std::uint64_t seed = 1;         ///< bootstrap seed (each metric draws its own stream from it)
  /// Only this scenario entry ("": every one).
  std::string scenario;
  /// Only grid points with these values ("m=100"; numbers compare by value,
  /// so m=100 matches 100.0). A side whose grid lacks the key (a planner run
  /// at one point) is not filtered by it; at least one side must have it.
  std::vector<std::string> at;
};

/// One metric over the pairs where both episodes define it.
struct PairedMetric {
  MetricId metric;
  int pairs = 0;
  double baseline_mean = 0.0;
  double against_mean = 0.0;
  double difference = 0.0;   ///< mean of against - baseline
  double ci_low = 0.0;       ///< bootstrap 95% interval of `difference`; NaN with no pairs
  double ci_high = 0.0;
  // Binary metrics only:
  int baseline_only = 0;     ///< pairs where only the baseline has it (1 vs 0)
  int against_only = 0;      ///< pairs where only the other planner has it
  double mcnemar_p = 1.0;    ///< exact two-sided; NaN for real metrics
  std::vector<std::uint64_t> discordant_seeds;  ///< seeds of the discordant pairs (binary metrics)
};

/// A pair whose episodes ended differently.
struct OutcomeChange {
  std::uint64_t seed = 0;
  std::string baseline;  ///< outcome name
  std::string against;
};

/// The comparison for one scenario and one pair of grid points.
struct PairedGroup {
  std::string scenario;
  std::string baseline_params;  ///< grid point, "k=v,..." ("" when none)
  std::string against_params;
  int pairs = 0;                ///< seeds both ran
  int baseline_unpaired = 0;    ///< seeds only the baseline ran
  int against_unpaired = 0;
  std::vector<PairedMetric> metrics;
  std::vector<OutcomeChange> outcome_changes;
};

/// Pairs the two labels' rows: per scenario, grid points are matched by
/// equal values when both planners sweep the same grid, a planner with a
/// single grid point is matched to each of the other's, and otherwise
/// equal grid points only. Throws vomcts::Error when a label has no rows
/// or nothing pairs, or when `scenario` / `at` select nothing (the message
/// lists what there is).
std::vector<PairedGroup> compare_rows(const std::vector<nlohmann::json>& rows, const CompareOptions& options);

/// compare.csv: one line per (group, metric).
std::string compare_csv(const std::vector<PairedGroup>& groups, const CompareOptions& options);

}  // namespace vomcts
