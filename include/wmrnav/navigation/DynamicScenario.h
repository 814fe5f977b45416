// A navigation scenario: a static scene (any format loadScene reads) plus what the initial map
// does not show: moving obstacles (polygon or disc, following timed waypoints, a constant
// velocity or a seeded random walk) and static obstacles unknown to the robot until its range
// sensor sees them. File format: docs/scene-format.md, section "Navigation scenarios".
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "wmrnav/scene/Polygon.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

/// A simulated 2-D range sensor mounted at the robot's reference point, looking along its yaw.
/// Each scan returns one noisy centroid per obstacle whose nearest point lies within `range`
/// and whose bearing (to the nearest point) is within +-fov/2 (no occlusion model).
struct RangeSensorModel {
  double range = 6.0;                   ///< [m]
  double fov = 2.0 * 3.14159265358979;  ///< [rad], full opening angle (2 pi: all around)
  double noise = 0.03;                  ///< std-dev of each coordinate of a return [m]
  double rate = 10.0;                   ///< scans per second [Hz]
};

struct MovingObstacleSpec {
  enum class Shape { kPolygon, kDisc };
  enum class Motion { kWaypoints, kConstantVelocity, kRandomWalk };
  std::string name;
  Shape shape = Shape::kDisc;
  /// Shape in the obstacle's own frame (centred on its reference point). A disc is represented
  /// by the regular 24-gon circumscribing it (conservative for collision and distance).
  Polygon local;
  double radius = 0.0;  ///< disc radius, or circumscribed radius of the polygon [m]
  Motion motion = Motion::kConstantVelocity;
  /// kWaypoints: times (strictly increasing, s) and positions; linear in between, holds the
  /// first position before the first time and the last after the last time; yaw follows the
  /// direction of travel (kept while standing).
  std::vector<double> times;
  std::vector<Eigen::Vector2d> points;
  /// kConstantVelocity and kRandomWalk: start position, yaw of the shape.
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< kConstantVelocity [m/s]
  /// kRandomWalk: walking speed, heading change std-dev per sqrt(s), the region it stays in
  /// (reflects at its edges) and how close it lets the robot come before turning away (people
  /// step aside; scripted kWaypoints / kConstantVelocity obstacles never do).
  double speed = 0.5;
  double turnStd = 1.0;
  Bounds region;
  double keepOut = 0.3;
};

struct DynamicScenario {
  std::string name;
  std::string sourcePath;
  /// The known map: static scene, robot, start and goal.
  Scene scene;
  std::vector<MovingObstacleSpec> moving;
  /// Static obstacles missing from the known map (revealed when the sensor sees them).
  std::vector<Polygon> unknown;
  RangeSensorModel sensor;
  double timeout = 60.0;  ///< [s] of simulated time

  /// The world as it really is at rest: known scene plus the unknown obstacles.
  Scene trueStaticScene() const;
};

/// Loads a scenario YAML. The static part is `scene: <file>` (resolved against the scenario's
/// folder, loaded with loadScene) and optional `start`, `goal` overrides. Throws ParseError
/// naming file, line and problem.
DynamicScenario loadDynamicScenario(const std::string& path);

}  // namespace wmrnav
