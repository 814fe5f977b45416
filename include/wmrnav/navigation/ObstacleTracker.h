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
//
// Manoeuvres: a constant-velocity model cannot foresee a cart that reverses or a walker that
// turns, and its covariance (white acceleration of accelNoise) stays small for them. Each track
// therefore also measures its observed acceleration, |v(t) - v(t - w)| / w over windows of
// manoeuvreWindow seconds, less what the velocity estimate's own uncertainty explains (two
// sigma of both estimates), and keeps the largest value seen, decaying with manoeuvreDecay.
// A prediction carries the displacement that acceleration can add, 0.5 a tau^2 (manoeuvre()),
// next to the Gaussian sigma(): the region a track may occupy grows with time and with how
// erratically it has moved.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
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
  double maxCoast = 1.0;  ///< [s] without an update, while in view, before a track is dropped
  /// [s] without an update while out of the sensor's view (behind the robot, beyond range):
  /// the track coasts on its prediction, with its growing uncertainty, so that a robot
  /// turning away from an obstacle does not forget it.
  double maxCoastHidden = 3.5;
  double manoeuvreWindow = 0.5;    ///< [s] velocity-change measurement window
  double manoeuvreDecay = 4.0;     ///< [s] e-folding time of the observed acceleration
  double maxManoeuvreAccel = 3.0;  ///< [m/s^2] cap of the observed acceleration
  double speedMargin = 0.1;        ///< [m/s] added to a track's speed bound (Track::speedBound)
};

struct Track {
  int id = 0;
  Eigen::Vector4d x = Eigen::Vector4d::Zero();  ///< x, y, vx, vy
  Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
  double radius = 0.0;
  double lastUpdate = 0.0;  ///< time of the last update [s]
  double lastInView = 0.0;  ///< last scan time at which the sensor could have seen it [s]
  /// At the last update: filtered position, its sigma [m] and a speed bound (estimated speed
  /// + two sigma of it + TrackerParams::speedMargin) [m/s]. A track that coasts can only be
  /// within reachRadius() of that position, however its Gaussian prediction has spread.
  Eigen::Vector2d updatePosition = Eigen::Vector2d::Zero();
  double updateSigma = 0.0, speedBound = 0.0;
  int hits = 0;
  bool confirmed = false;
  /// Observed manoeuvre acceleration [m/s^2] (see the header comment), and the velocity
  /// snapshot it is measured against.
  double accel = 0.0;
  Eigen::Vector2d vRef = Eigen::Vector2d::Zero();
  double vRefVar = 0.0, tRef = -1.0;

  Eigen::Vector2d position() const { return x.head<2>(); }
  Eigen::Vector2d velocity() const { return x.tail<2>(); }
};

/// Predicted position of a track tau seconds after its state time, with its covariance.
struct Prediction {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  /// Displacement the track's observed manoeuvre acceleration can add by then [m].
  double manoeuvre = 0.0;
  /// Square root of the largest eigenvalue of cov [m].
  double sigma() const;
};

class ObstacleTracker {
 public:
  explicit ObstacleTracker(const TrackerParams& params = {});

  /// Propagates all tracks to time t and fuses the scan taken at t. inView(p) (optional) says
  /// whether the sensor could have seen an obstacle at p in this scan; tracks outside it are
  /// kept for maxCoastHidden instead of maxCoast. Without it every track counts as in view.
  /// keep(p) (optional): a track out of view whose predicted position satisfies it is kept
  /// beyond maxCoastHidden (e.g. one close to a robot that has turned away from it).
  void update(double t, const std::vector<SensorReturn>& scan,
              const std::function<bool(const Eigen::Vector2d&)>& inView = {},
              const std::function<bool(const Eigen::Vector2d&)>& keep = {});
  /// Propagates all tracks to t without a measurement (no-op for t <= time()).
  void predictTo(double t);
  double time() const { return t_; }
  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackerParams& params() const { return params_; }

  /// Prediction of a track tau >= 0 seconds ahead of time().
  Prediction predict(const Track& track, double tau) const;
  /// Radius of the disc around track.updatePosition that the obstacle's reference point
  /// cannot leave by tau seconds after time() (speed bound x time since the last update,
  /// plus two sigma of the position then).
  double reachRadius(const Track& track, double tau) const {
    return 2.0 * track.updateSigma + track.speedBound * (t_ - track.lastUpdate + tau);
  }

 private:
  void propagate(Track& tr, double dt) const;
  void observeManoeuvre(Track& tr, double t) const;

  TrackerParams params_;
  std::vector<Track> tracks_;
  double t_ = 0.0;
  int nextId_ = 0;
};

}  // namespace wmrnav
