// Ground-truth simulation of a scenario's moving obstacles. Waypoint and constant-velocity
// obstacles are closed-form functions of time; random walkers are integrated step by step from
// a seeded generator (the same seed gives the same walk as long as the robot drives the same).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "wmrnav/navigation/DynamicScenario.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class MovingObstacles {
 public:
  MovingObstacles(const std::vector<MovingObstacleSpec>& specs, std::uint64_t seed);

  /// Advances every obstacle to time t + dt (dt > 0). Random walkers turn away from `robot`
  /// when a step would bring them within keepOut + radius of it.
  void step(double dt, const Eigen::Vector2d& robot);
  double time() const { return t_; }
  std::size_t size() const { return specs_.size(); }
  const MovingObstacleSpec& spec(std::size_t i) const { return specs_[i]; }
  /// Pose of obstacle i now (reference point and shape yaw).
  const Pose2& pose(std::size_t i) const { return poses_[i]; }
  /// World velocity of obstacle i now [m/s].
  const Eigen::Vector2d& velocity(std::size_t i) const { return vel_[i]; }
  /// Shape of obstacle i now, in the world frame.
  Polygon polygon(std::size_t i) const { return specs_[i].local.transformed(poses_[i]); }

  /// Pose of a closed-form obstacle (waypoints / constant velocity) at any time t.
  static Pose2 poseAt(const MovingObstacleSpec& s, double t, Eigen::Vector2d* velocity = nullptr);

 private:
  std::vector<MovingObstacleSpec> specs_;
  std::vector<Pose2> poses_;
  std::vector<Eigen::Vector2d> vel_;
  std::vector<double> heading_;  // random walkers' walking direction
  std::mt19937_64 rng_;
  double t_ = 0.0;
};

}  // namespace wmrnav
