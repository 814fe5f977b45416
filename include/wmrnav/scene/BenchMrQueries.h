// Start/goal poses for the Bench-MR polygon environments (parking1-3, warehouse, warehouse2),
// from ../shared/maps/BENCHMR.md section 3.6: the benchmark notebook's five pairs per map shifted
// into the current SVG frame (our derivation), plus Bench-MR's own warehouse2 pair. One table for
// the tests, benchmarks and anyone comparing against Bench-MR.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav::benchmr {

struct Query {
  const char* map;       ///< SVG stem under polygon/: "parking1", ..., "warehouse2"
  int index;             ///< position in BENCHMR.md's table for that map
  Pose2 start, goal;
};

/// The robot footprint SVG Bench-MR uses with a map (car.svg, or warehouse_robot.svg).
inline std::string footprintFor(const std::string& map) {
  return map.rfind("warehouse", 0) == 0 ? "warehouse_robot.svg" : "car.svg";
}

/// Every query, in BENCHMR.md order.
inline const std::vector<Query>& polygonQueries() {
  static const std::vector<Query> q = {
      {"parking1", 0, {1.34, -7.01, 0.0}, {9.06, -12.46, -1.58}},
      {"parking1", 1, {9.06, -12.46, -1.58}, {1.34, -7.01, 3.14}},
      {"parking1", 2, {9.06, -12.46, -1.58}, {11.34, -12.46, 1.58}},
      {"parking1", 3, {9.06, -12.46, -1.58}, {16.34, -7.01, 0.0}},
      {"parking1", 4, {16.34, -7.01, 3.14}, {9.06, -12.46, -1.58}},
      {"parking2", 0, {1.32, -6.99, 0.0}, {12.23, -1.99, 1.57}},
      {"parking2", 1, {12.23, -1.99, 1.57}, {1.32, -6.99, 3.14}},
      {"parking2", 2, {1.32, -6.99, 0.0}, {14.82, -11.72, 1.57}},
      {"parking2", 3, {14.82, -11.72, 1.57}, {1.32, -6.99, 3.14}},
      {"parking2", 4, {14.82, -11.72, 1.57}, {12.23, -1.99, 1.57}},
      {"parking3", 0, {24.47, -11.72, 0.0}, {12.42, -9.11, 0.0}},
      {"parking3", 1, {14.02, -11.72, 0.0}, {28.52, -15.45, 0.0}},
      {"parking3", 2, {28.52, -15.45, 3.14}, {14.02, -11.72, 3.14}},
      {"parking3", 3, {28.52, -11.95, 3.14}, {13.52, -8.95, 3.14}},
      {"parking3", 4, {13.52, -8.95, 0.0}, {28.52, -11.95, 0.0}},
      {"warehouse", 0, {8.63, -7.62, -1.58}, {76.13, -9.67, -1.58}},
      {"warehouse", 1, {8.63, -67.17, 0.0}, {66.13, -6.67, 0.0}},
      {"warehouse", 2, {25.63, -40.17, 1.58}, {59.13, -40.17, 1.58}},
      {"warehouse", 3, {76.13, -67.17, 3.14}, {25.63, -12.17, 1.58}},
      {"warehouse", 4, {14.13, -17.17, 3.14}, {77.13, -17.17, 1.58}},
      // Bench-MR's own warehouse2 pair (BENCHMR.md 3.6, first list).
      {"warehouse2", 0, {7.5, -10.0, -1.58}, {116.0, -70.0, -1.58}},
  };
  return q;
}

}  // namespace wmrnav::benchmr
