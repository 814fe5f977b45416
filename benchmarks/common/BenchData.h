// Benchmark helpers: locating the shared maps (same rule as the tests), thread CPU time, median,
// the ROS queries of benchmarks/configs/exp3_ros.yaml.
#pragma once
#include <algorithm>
#include <cstdlib>
#include <ctime>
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
/// This thread's CPU time [s].
inline double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
/// The upper median (v[n / 2] sorted), 0 when empty.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}
/// The 6 queries of benchmarks/configs/exp3_ros.yaml (map ros/<file>.yaml, 0.30 m square robot).
struct RosQuery {
  const char* file;
  Pose2 start, goal;
};
inline std::vector<RosQuery> rosQueries() {
  return {{"warehouse", {-12.0, -20.0, 1.5708}, {12.0, 15.0, 0.0}},
          {"warehouse", {-5.5, -10.0, 1.5708}, {2.0, -10.0, -1.5708}},
          {"depot", {2.0, 2.0, 0.0}, {28.0, 13.0, 0.0}},
          {"depot", {17.0, 3.2, 1.5708}, {5.0, 12.0, 3.14159}},
          {"tb3_sandbox", {-2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}},
          {"tb3_sandbox", {-0.55, -2.0, 1.5708}, {0.55, 2.0, 1.5708}}};
}
}  // namespace wmrnav::bench
