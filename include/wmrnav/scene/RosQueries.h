// The ROS map_server queries of benchmarks/configs/exp3_ros.yaml (scenes and queries in its
// order; footprint 0.30 m x 0.30 m), as one table for the tests and benchmarks that run them
// outside the OMPL benchmark harness (as BenchMrQueries.h for the Bench-MR maps).
#pragma once

#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav::ros {

struct Query {
  const char* map;  ///< stem under ros/: "warehouse", "depot", "tb3_sandbox"
  int index;        ///< position among that map's queries in exp3_ros.yaml
  Pose2 start, goal;
};

/// The robot of exp3: a 0.30 m x 0.30 m square (TurtleBot3 Waffle sized) [m].
constexpr double kFootprintSide = 0.30;

inline const std::vector<Query>& exp3Queries() {
  static const std::vector<Query> q = {
      {"warehouse", 0, {-12.0, -20.0, 1.5708}, {12.0, 15.0, 0.0}},
      {"warehouse", 1, {-5.5, -10.0, 1.5708}, {2.0, -10.0, -1.5708}},
      {"depot", 0, {2.0, 2.0, 0.0}, {28.0, 13.0, 0.0}},
      {"depot", 1, {17.0, 3.2, 1.5708}, {5.0, 12.0, 3.14159}},
      {"tb3_sandbox", 0, {-2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}},
      {"tb3_sandbox", 1, {-0.55, -2.0, 1.5708}, {0.55, 2.0, 1.5708}},
  };
  return q;
}

}  // namespace wmrnav::ros
