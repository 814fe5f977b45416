// Benchmark helpers: locating the shared maps (same rule as the tests), thread CPU time, median,
// the scenes of the ROS queries of benchmarks/configs/exp3_ros.yaml (scene/RosMapQueries.h).
#pragma once
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "wmrnav/scene/Polygon.h"
#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/RosMapQueries.h"
#include "wmrnav/scene/Scene.h"
#include "wmrnav/scene/SceneLoader.h"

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
/// The scene of one exp3 ROS query: its map under data/ros, the 0.30 m square robot, start, goal.
inline std::shared_ptr<Scene> rosQueryScene(const std::filesystem::path& data,
                                            const rosmaps::Query& r) {
  auto s =
      std::make_shared<Scene>(loadScene((data / "ros" / (std::string(r.map) + ".yaml")).string()));
  s->robot.footprint = Polygon::rectangle(rosmaps::kFootprintSide, rosmaps::kFootprintSide);
  s->start = r.start;
  s->goal = r.goal;
  return s;
}
/// "ros_<map>#<index>", the label every benchmark prints.
inline std::string rosQueryLabel(const rosmaps::Query& r) {
  return "ros_" + std::string(r.map) + "#" + std::to_string(r.index);
}
/// The options of the query benchmarks: --runs N (>= 1), --time S, --only LABEL-SUBSTRING.
struct QueryArgs {
  int runs = 3;
  double timeLimit = 10.0;
  std::string only;
};
/// Parses "--key value" pairs into `a`; `extra(key, value)` takes a program's own keys (true when
/// taken). Prints the key and returns false on an unknown one.
template <class Extra>
bool parseQueryArgs(int argc, char** argv, QueryArgs& a, Extra&& extra) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--runs")
      a.runs = std::max(1, std::atoi(v.c_str()));
    else if (k == "--time")
      a.timeLimit = std::atof(v.c_str());
    else if (k == "--only")
      a.only = v;
    else if (!extra(k, v)) {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return false;
    }
  }
  return true;
}
inline bool parseQueryArgs(int argc, char** argv, QueryArgs& a) {
  return parseQueryArgs(argc, argv, a,
                        [](const std::string&, const std::string&) { return false; });
}
}  // namespace wmrnav::bench
