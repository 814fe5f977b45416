#include "wmrnav/navigation/MovingObstacles.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Angle.h"

namespace wmrnav {

MovingObstacles::MovingObstacles(const std::vector<MovingObstacleSpec>& specs, std::uint64_t seed)
    : specs_(specs), rng_(seed * 0x9E3779B97F4A7C15ULL + 17) {
  poses_.resize(specs_.size());
  vel_.assign(specs_.size(), Eigen::Vector2d::Zero());
  heading_.assign(specs_.size(), 0.0);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const auto& s = specs_[i];
    if (s.motion == MovingObstacleSpec::Motion::kRandomWalk) {
      heading_[i] = u(rng_);
      poses_[i] = {s.start.x(), s.start.y(), s.yaw};
      vel_[i] = s.speed * Eigen::Vector2d(std::cos(heading_[i]), std::sin(heading_[i]));
    } else {
      poses_[i] = poseAt(s, 0.0, &vel_[i]);
    }
  }
}

Pose2 MovingObstacles::poseAt(const MovingObstacleSpec& s, double t, Eigen::Vector2d* velocity) {
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  Pose2 p;
  if (s.motion == MovingObstacleSpec::Motion::kConstantVelocity) {
    v = s.velocity;
    const Eigen::Vector2d q = s.start + t * v;
    p = {q.x(), q.y(), s.yaw};
  } else {
    // Waypoints: yaw = direction of the current (or last moving) segment.
    const auto& T = s.times;
    const auto& P = s.points;
    double yaw = s.yaw;
    for (std::size_t k = 0; k + 1 < P.size(); ++k) {
      if ((P[k + 1] - P[k]).norm() > 1e-12) {
        yaw = std::atan2(P[k + 1].y() - P[k].y(), P[k + 1].x() - P[k].x());
        if (T[k + 1] > t) break;
      }
    }
    Eigen::Vector2d q = P.back();
    if (t <= T.front()) {
      q = P.front();
    } else if (t < T.back()) {
      const std::size_t k =
          static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
      const double a = (t - T[k]) / (T[k + 1] - T[k]);
      q = P[k] + a * (P[k + 1] - P[k]);
      v = (P[k + 1] - P[k]) / (T[k + 1] - T[k]);
    }
    p = {q.x(), q.y(), wrapAngle(yaw + s.yaw)};
  }
  if (velocity) *velocity = v;
  return p;
}

void MovingObstacles::step(double dt, const Eigen::Vector2d& robot) {
  t_ += dt;
  std::normal_distribution<double> n01(0.0, 1.0);
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const auto& s = specs_[i];
    if (s.motion != MovingObstacleSpec::Motion::kRandomWalk) {
      poses_[i] = poseAt(s, t_, &vel_[i]);
      continue;
    }
    double h = heading_[i] + s.turnStd * std::sqrt(dt) * n01(rng_);
    const Eigen::Vector2d p = poses_[i].position();
    Eigen::Vector2d d(std::cos(h), std::sin(h));
    Eigen::Vector2d q = p + s.speed * dt * d;
    // Reflect at the region's edges (keeping the reference point inside the region).
    if (q.x() < s.region.xmin || q.x() > s.region.xmax) d.x() = -d.x();
    if (q.y() < s.region.ymin || q.y() > s.region.ymax) d.y() = -d.y();
    h = std::atan2(d.y(), d.x());
    q = p + s.speed * dt * d;
    // Step aside for the robot: a step that enters the keep-out disc turns the walker straight
    // away from the robot (and it waits if even that does not leave the disc).
    const double keep = s.keepOut + s.radius;
    if ((q - robot).norm() < keep && (q - robot).norm() < (p - robot).norm()) {
      const Eigen::Vector2d away = (p - robot).normalized();
      h = std::atan2(away.y(), away.x());
      q = p + s.speed * dt * away;
      if (q.x() < s.region.xmin || q.x() > s.region.xmax || q.y() < s.region.ymin ||
          q.y() > s.region.ymax)
        q = p;
    }
    heading_[i] = h;
    vel_[i] = (q - p) / dt;
    poses_[i] = {q.x(), q.y(), s.yaw};
  }
}

}  // namespace wmrnav
