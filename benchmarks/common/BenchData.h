// Benchmark helpers: locating the shared maps (same rule as the tests).
#pragma once
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav::bench {
inline std::filesystem::path dataDir() {
  if (const char* env = std::getenv("WMRNAV_DATA_DIR"); env && *env) return env;
  return WMRNAV_DEFAULT_DATA_DIR;
}
inline std::filesystem::path projectMap(const char* name) {
  return std::filesystem::path(WMRNAV_SOURCE_DIR) / "maps" / name;
}
/// The ROS-map queries of benchmarks/configs/exp3_ros.yaml (0.30 m x 0.30 m footprint), two per
/// map under <data>/ros/<file>.yaml; index = the query's place within its map (0 or 1).
struct RosQuery {
  const char* file;
  Pose2 start, goal;
};
inline std::vector<RosQuery> exp3RosQueries() {
  return {{"warehouse", {-12.0, -20.0, 1.5708}, {12.0, 15.0, 0.0}},
          {"warehouse", {-5.5, -10.0, 1.5708}, {2.0, -10.0, -1.5708}},
          {"depot", {2.0, 2.0, 0.0}, {28.0, 13.0, 0.0}},
          {"depot", {17.0, 3.2, 1.5708}, {5.0, 12.0, 3.14159}},
          {"tb3_sandbox", {-2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}},
          {"tb3_sandbox", {-0.55, -2.0, 1.5708}, {0.55, 2.0, 1.5708}}};
}
}  // namespace wmrnav::bench
