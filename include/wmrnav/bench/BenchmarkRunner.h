// Runs a BenchmarkConfig with ompl::tools::Benchmark: one OMPL log per scene x query x time
// limit (an OMPL "experiment"), readable by ompl_benchmark_statistics, plus a JSON sidecar with
// the scenes' geometry and each planner's best path (OMPL logs hold no paths).
//
// Extra run properties, computed after every run on the planner's solution (Bench-MR metric
// definitions, path interpolated to 500 states; see PathMetrics.h):
//   "path length REAL", "max curvature REAL", "normalized curvature REAL", "aol REAL",
//   "cusps INTEGER", "min clearance REAL", "mean clearance REAL" (FCL footprint distance),
//   "footprint collision BOOLEAN" (exact swept check of every solution segment with the real
//   footprint, plus the interpolated states), "smoothing time REAL" (post-processing share of
//   SmoothedPlanner, 0 otherwise), "path states INTEGER".
// Experiment properties: "scene", "scene_file", "query", "query_index", "start", "goal".
#pragma once

#include <string>
#include <vector>

#include "wmrnav/bench/BenchmarkConfig.h"

namespace wmrnav {

struct BenchmarkRunOptions {
  std::string outDir = "bench-out";
  unsigned shardIndex = 0;  ///< 0-based
  unsigned shardCount = 1;
  unsigned runsOverride = 0;  ///< > 0 replaces the config's run count
  bool progress = true;       ///< progress on stderr (a live line on a terminal)
};

struct BenchmarkRunResult {
  std::vector<std::string> logFiles;  ///< one per experiment this shard touched
  std::string pathsFile;              ///< the JSON sidecar
  std::size_t tasks = 0;              ///< planner x experiment pairs run
  std::size_t runs = 0;               ///< planner runs done
};

/// Throws InvalidArgument for a bad shard or an unknown planner/parameter (before running
/// anything), Error when the output cannot be written.
BenchmarkRunResult runBenchmark(const BenchmarkConfig& config, const BenchmarkRunOptions& options);

struct TrackingRunResult {
  std::string csvFile;     ///< one row per (scene, query, controller, run)
  std::string tracesFile;  ///< JSON: scenes, reference paths, one executed trace per controller
  std::size_t queries = 0, failedPlans = 0, runs = 0;
};

/// The `tracking:` section: per scene and query, plans once with tracking.pathPlanner
/// (plan_time), then runs every controller `runs` times on that same path in the closed-loop
/// Simulator (wheel-speed noise seeded by run index, collisions against the footprint). Throws
/// InvalidArgument when the config has no tracking section or names unknown controllers.
TrackingRunResult runTrackingBenchmark(const BenchmarkConfig& config, const std::string& outDir,
                                       bool progress = true);

/// File-name-safe form of a label (letters, digits, '-', '_', '.' kept; the rest -> '_').
std::string sanitizeFileName(const std::string& s);

}  // namespace wmrnav
