// Configuration of an OMPL benchmark sweep (`wmrnav bench CONFIG`), read from YAML.
// Format (docs/bench-format.md):
//
//   name: smoke
//   time_limit: 1.0          # seconds per run; a list runs every experiment at each limit
//   memory_limit: 4096       # MB per run
//   runs: 5                  # runs per planner and experiment
//   seed: 1                  # optional OMPL RNG seed
//   planner_configs:         # MoveIt ompl_planning.yaml convention: name -> type + params
//     RRTConnect: {type: geometric::RRTConnect, range: 0.0}
//     AStarBSpline: {type: wmrnav::Smoothed(wmrnav::AStar)}
//   planners: [RRTConnect, AStarBSpline]   # optional: which configs, in this order
//   scenes:
//     - file: ../../maps/office.yaml        # anything loadScene reads; relative to this file;
//                                           # ${VAR} expands from the environment
//       name: office                        # optional (default: the scene's own name)
//       footprint: ${WMRNAV_DATA_DIR}/polygon/car.svg   # or [[x, y], ...], {rectangle: [l, w]},
//       LxW,
//                                           # or "point"; optional override of the scene's robot
//       state_space: se2                    # or realvector (x, y only; point robots)
//       goal_threshold: 1.0e-6              # state-space distance accepted at the goal
//       queries:                            # optional (default: the scene's start/goal)
//         - {start: [x, y, yaw], goal: [x, y, yaw]}
//       movingai_scenarios: {file: x.map.scen, lines: [2, 10]}   # queries from .scen lines
#pragma once

#include <map>
#include <string>
#include <vector>

#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

struct BenchmarkPlannerConfig {
  std::string name;  ///< config name: the planner's name in the log ("geometric_<name>")
  std::string type;  ///< registry name, e.g. "geometric::RRTConnect"
  std::map<std::string, std::string> params;
};

struct BenchmarkQuery {
  Pose2 start, goal;
  /// "q0", or "scen-line-12" for MovingAI scenarios. No spaces: ompl_benchmark_statistics
  /// takes the last word of the experiment line as the experiment name.
  std::string label;
};

struct BenchmarkSceneConfig {
  std::string name;
  std::string file;  ///< resolved path
  Scene scene;       ///< loaded, footprint override applied
  bool realVector = false;
  double goalThreshold = 1e-6;
  std::vector<BenchmarkQuery> queries;
};

/// Optional `tracking:` section: every controller tracks the same smoothed path per query
/// (`wmrnav bench-track`). Keys: path_planner (a planner_configs name), plan_time [s],
/// controllers (ControllerRegistry names), runs, wheel_speed_noise [rad/s], initial_offset
/// [x, y, yaw] in the path start frame, plan_inflation [m].
struct TrackingBenchmarkConfig {
  bool enabled = false;
  std::string pathPlanner;
  double planTime = 5.0;
  std::vector<std::string> controllers{"wmrnav::FuzzyController", "wmrnav::PurePursuit",
                                       "wmrnav::KanayamaController"};
  unsigned runs = 5;
  double wheelSpeedNoise = 0.0;
  Pose2 initialOffset;
  /// Plan with the footprint's vertices pushed this far [m] outward from the reference point,
  /// track with the real one: shortest paths graze obstacles, so tracking needs a margin.
  double planInflation = 0.0;
};

struct BenchmarkConfig {
  std::string name;
  std::string sourcePath;
  std::vector<double> timeLimits{1.0};
  double memoryLimit = 4096.0;
  unsigned runs = 10;
  bool hasSeed = false;
  unsigned long seed = 0;
  std::vector<BenchmarkPlannerConfig> planners;  ///< in run order
  std::vector<BenchmarkSceneConfig> scenes;
  TrackingBenchmarkConfig tracking;
};

/// Loads and validates a config; scenes are loaded too. Throws ParseError (file:line:column)
/// for malformed input, unknown keys, missing files, invalid poses.
BenchmarkConfig loadBenchmarkConfig(const std::string& path);

/// One unit of work: a planner on one scene, query and time limit. The sweep is the ordered
/// product scene x query x time limit x planner; shards take every N-th task.
struct BenchmarkTask {
  std::size_t scene = 0, query = 0, timeLimit = 0, planner = 0;
};
std::vector<BenchmarkTask> benchmarkTasks(const BenchmarkConfig& config);
/// Tasks of shard `index` (0-based) of `count`: task k belongs to shard k mod count.
/// Throws InvalidArgument unless 0 <= index < count.
std::vector<BenchmarkTask> shardTasks(const std::vector<BenchmarkTask>& tasks, unsigned index,
                                      unsigned count);

}  // namespace wmrnav
