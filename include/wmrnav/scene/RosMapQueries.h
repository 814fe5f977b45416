// Start/goal poses for the ROS occupancy maps (warehouse, depot, tb3_sandbox under
// ../shared/maps/ros/): the hand-picked queries of benchmarks/configs/exp3_ros.yaml, in its order,
// for a 0.30 m x 0.30 m robot. One table for the tests and benchmarks that run them outside the
// YAML sweep; keep it equal to the config.
#pragma once

#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav::rosmaps {

struct Query {
  const char* map;  ///< YAML stem under ros/: "warehouse", "depot", "tb3_sandbox"
  int index;        ///< position in that map's query list in exp3_ros.yaml
  Pose2 start, goal;
};

/// Side of the square robot exp3_ros.yaml uses [m].
inline constexpr double kFootprintSide = 0.30;

/// Every query, in exp3_ros.yaml order.
inline const std::vector<Query>& rosQueries() {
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

}  // namespace wmrnav::rosmaps
