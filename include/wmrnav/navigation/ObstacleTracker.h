// Estimation and prediction of moving obstacles from noisy range-sensor returns: one
// constant-velocity Kalman filter per track (state x, y, vx, vy; white-acceleration process
// noise), the paper's "predicting theorem" made explicit.
//
// Data association (per scan): global nearest neighbour, greedy. Every (track, return) pair is
// scored by the squared Mahalanobis distance of the return to the track's predicted measurement
// (innovation covariance S = H P H^T + R); pairs beyond the 99 % chi-square gate (9.21, 2 dof)
// are never matched; the remaining pairs are taken in increasing order, each track and return
// at most once. Unmatched returns start tentative tracks (velocity 0, large velocity variance);
// a track is confirmed after `confirmHits` updates and deleted when it has not been updated for
// `maxCoast` seconds. Returns also carry the obstacle's size (circumscribed radius), which a
// track keeps as the largest seen.
//
// Prediction: mean(t + tau) = p + v tau; covariance F(tau) P F(tau)^T + Q(tau), so the
// positional uncertainty grows with tau (roughly P_vv tau^2 + q tau^3 / 3).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace wmrnav {

/// One sensor return: a measured obstacle centroid and the obstacle's radius.
struct SensorReturn {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double radius = 0.0;
  int truth = -1;  ///< index of the obstacle that produced it (diagnostics only, not used)
};

struct TrackerParams {
  double measurementNoise = 0.03;  ///< std-dev per coordinate [m] (the sensor's)
  double accelNoise = 0.2;         ///< white-acceleration spectral density sqrt [m/s^2]
  double initialSpeedStd = 1.0;    ///< velocity std-dev of a new track [m/s]
  double gate = 9.21;              ///< chi-square gate (99 %, 2 dof)
  int confirmHits = 2;
  double maxCoast = 1.0;  ///< [s] without an update before a track is dropped
};

struct Track {
  int id = 0;
  Eigen::Vector4d x = Eigen::Vector4d::Zero();  ///< x, y, vx, vy
  Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
  double radius = 0.0;
  double lastUpdate = 0.0;  ///< time of the last update [s]
  int hits = 0;
  bool confirmed = false;

  Eigen::Vector2d position() const { return x.head<2>(); }
  Eigen::Vector2d velocity() const { return x.tail<2>(); }
};

/// Predicted position of a track tau seconds after its state time, with its covariance.
struct Prediction {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  /// Square root of the largest eigenvalue of cov [m].
  double sigma() const;
};

class ObstacleTracker {
 public:
  explicit ObstacleTracker(const TrackerParams& params = {});

  /// Propagates all tracks to time t and fuses the scan taken at t.
  void update(double t, const std::vector<SensorReturn>& scan);
  /// Propagates all tracks to t without a measurement (no-op for t <= time()).
  void predictTo(double t);
  double time() const { return t_; }
  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackerParams& params() const { return params_; }

  /// Prediction of a track tau >= 0 seconds ahead of time().
  Prediction predict(const Track& track, double tau) const;
  /// Number of tracks ever started (diagnostics).
  int tracksStarted() const { return nextId_; }

 private:
  void propagate(Track& tr, double dt) const;

  TrackerParams params_;
  std::vector<Track> tracks_;
  double t_ = 0.0;
  int nextId_ = 0;
};

}  // namespace wmrnav
