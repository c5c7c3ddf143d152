#pragma once
// Every size limit vomcts enforces on user input, in one place. Each is
// documented (value, why, the error it gives) in the table of
// docs/hardening.md, "Limits"; change both together. A limit is checked
// before anything it bounds is allocated.
#include <cstddef>
#include <cstdint>

namespace vomcts::limits {

// --- Files read ---------------------------------------------------------
/// Bytes of one scenario, regression or included YAML file.
inline constexpr std::size_t kScenarioFileBytes = std::size_t{64} << 20;
/// Bytes of one sweep spec.
inline constexpr std::size_t kSweepSpecBytes = std::size_t{16} << 20;
/// Bytes of a playback CSV. It is streamed (never held whole): 8 bytes per
/// row in a first pass, then 16 bytes per replayed row, so at most 2x a file
/// of minimal 8-byte rows (1 GiB at this limit); measured 0.9x-1.6x.
inline constexpr std::size_t kPlaybackFileBytes = std::size_t{512} << 20;
/// Bytes of a recorded-pedestrian file (obsmat, trajnet ndjson). It is
/// streamed line by line; what is held is ~40 bytes per annotation row
/// (a 1e6-row obsmat, ~120 MB, holds ~40 MB), and the pedestrians are
/// counted as they appear (kObstacles).
inline constexpr std::size_t kRecordingFileBytes = std::size_t{1} << 30;
/// Bytes of one line of a recording (a row is ~100 bytes).
inline constexpr std::size_t kRecordingLineBytes = std::size_t{1} << 20;
/// Bytes of an OpenTraj map.xml (`walls_from`).
inline constexpr std::size_t kMapXmlFileBytes = std::size_t{16} << 20;
/// `<Line>` walls of one map.xml, counted as they are read (the data sets'
/// have 5 to 8; each wall costs every step of the world and of placement).
inline constexpr std::size_t kMapXmlWalls = 10'000;
/// Coordinates in a map.xml, m (as a recording's positions): beyond it a
/// number is not a place in a scene.
inline constexpr double kSceneCoordinate = 1e6;
/// Bytes of an episode record read back (replay).
inline constexpr std::size_t kRecordFileBytes = std::size_t{512} << 20;

// --- YAML structure (sim/yaml_reader.hpp, every YAML file) ---------------
/// Nodes of one YAML document counted after alias expansion: `*a` costs as
/// many nodes as the node `&a` names. Bounds "billion laughs" files.
inline constexpr std::size_t kYamlNodes = 1'000'000;
/// Nesting depth of mappings and lists (the root mapping is depth 1).
inline constexpr int kYamlDepth = 64;

// --- Scenario totals ----------------------------------------------------
/// Obstacles of one scenario, summed over every group's `count`.
inline constexpr long kObstacles = 100'000;
/// Work of the recorded window search (the window start clear of the
/// robot's start): window starts tried (window_stride / annotation step,
/// within the recording) x pedestrians, checked when the scenario is read.
/// At the cap a seed's search takes ~1 s; the data sets' need < 10^5.
inline constexpr double kWindowSearchSamples = 1e7;
/// Episode steps (`episode.max_steps`, `--max-steps`).
inline constexpr long kEpisodeSteps = 10'000'000;

// --- Sweeps ---------------------------------------------------------------
/// Cells (scenarios x planners x grid points x seeds) of one sweep. A cell
/// is its key, a few numbers and a pointer to what its entry shares
/// (sweep::CellGroup): a spec at the cap plans in 500 MiB of address space
/// (~250 MB RSS; measured in docs/hardening.md, checked by
/// tests/hostile/run.sh). The paper's two specs have 1450 and 2900 cells.
inline constexpr std::size_t kSweepCells = 1'000'000;
/// Bytes of one row (line) of a sweep's episodes.jsonl. Rows are streamed,
/// so this bounds what one line may hold: the planning times of 10^7 steps
/// (kEpisodeSteps) take ~90 MB.
inline constexpr std::size_t kSweepRowBytes = std::size_t{256} << 20;
/// Seeds: the largest seed value (as episode.seed).
inline constexpr long kMaxSeed = long{1} << 62;

}  // namespace vomcts::limits
