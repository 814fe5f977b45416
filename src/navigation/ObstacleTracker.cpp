#include "wmrnav/navigation/ObstacleTracker.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <tuple>

namespace wmrnav {
namespace {

Eigen::Matrix4d transition(double dt) {
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  return F;
}

/// Discrete white-noise-acceleration covariance for spectral density q (per axis).
Eigen::Matrix4d processNoise(double dt, double q) {
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  const double a = q * dt * dt * dt / 3.0, b = q * dt * dt / 2.0, c = q * dt;
  Q(0, 0) = Q(1, 1) = a;
  Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = b;
  Q(2, 2) = Q(3, 3) = c;
  return Q;
}

}  // namespace

double Prediction::sigma() const {
  // Largest eigenvalue of the symmetric 2x2 covariance, closed form (called per candidate
  // motion by the safety layer).
  const double a = cov(0, 0), b = 0.5 * (cov(0, 1) + cov(1, 0)), c = cov(1, 1);
  const double h = 0.5 * (a - c);
  return std::sqrt(std::max(0.0, 0.5 * (a + c) + std::sqrt(h * h + b * b)));
}

ObstacleTracker::ObstacleTracker(const TrackerParams& params) : params_(params) {}

void ObstacleTracker::propagate(Track& tr, double dt) const {
  if (!(dt > 0.0)) return;
  const Eigen::Matrix4d F = transition(dt);
  tr.x = F * tr.x;
  const double q = params_.accelNoise * params_.accelNoise;
  tr.P = F * tr.P * F.transpose() + processNoise(dt, q);
}

void ObstacleTracker::observeManoeuvre(Track& tr, double t) const {
  const double vVar = std::max(tr.P(2, 2), tr.P(3, 3));
  if (tr.tRef < 0.0) {
    tr.vRef = tr.velocity();
    tr.vRefVar = vVar;
    tr.tRef = t;
    return;
  }
  const double w = t - tr.tRef;
  if (w < params_.manoeuvreWindow) return;
  // The part of the velocity change that the estimates' own uncertainty does not explain.
  const double dv = (tr.velocity() - tr.vRef).norm() - 2.0 * std::sqrt(vVar + tr.vRefVar);
  const double a = std::min(params_.maxManoeuvreAccel, std::max(0.0, dv) / w);
  tr.accel = std::max(a, tr.accel * std::exp(-w / params_.manoeuvreDecay));
  tr.vRef = tr.velocity();
  tr.vRefVar = vVar;
  tr.tRef = t;
}

void ObstacleTracker::predictTo(double t) {
  if (!(t > t_)) return;
  for (Track& tr : tracks_) propagate(tr, t - t_);
  t_ = t;
}

Prediction ObstacleTracker::predict(const Track& track, double tau) const {
  // Positional block of F P F^T + Q in closed form (F = [I tau I; 0 I]).
  const double t = std::max(0.0, tau);
  const double q = params_.accelNoise * params_.accelNoise;
  const Eigen::Matrix4d& P = track.P;
  Prediction p;
  p.mean = track.x.head<2>() + t * track.x.tail<2>();
  p.cov = P.topLeftCorner<2, 2>() + t * (P.topRightCorner<2, 2>() + P.bottomLeftCorner<2, 2>()) +
          t * t * P.bottomRightCorner<2, 2>() + Eigen::Matrix2d::Identity() * (q * t * t * t / 3.0);
  p.manoeuvre = 0.5 * track.accel * t * t;
  return p;
}

void ObstacleTracker::update(double t, const std::vector<SensorReturn>& scan,
                             const std::function<bool(const Eigen::Vector2d&)>& inView,
                             const std::function<bool(const Eigen::Vector2d&)>& keep) {
  predictTo(t);
  const double r2 = params_.measurementNoise * params_.measurementNoise;
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * r2;
  // Score every gated (track, return) pair by its squared Mahalanobis distance.
  std::vector<std::tuple<double, int, int>> pairs;
  for (std::size_t i = 0; i < tracks_.size(); ++i) {
    const Eigen::Matrix2d S = tracks_[i].P.topLeftCorner<2, 2>() + R;
    const Eigen::Matrix2d Si = S.inverse();
    for (std::size_t j = 0; j < scan.size(); ++j) {
      const Eigen::Vector2d y = scan[j].position - tracks_[i].x.head<2>();
      const double d2 = y.dot(Si * y);
      if (d2 <= params_.gate) pairs.emplace_back(d2, static_cast<int>(i), static_cast<int>(j));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> trackUsed(tracks_.size(), 0), retUsed(scan.size(), 0);
  for (const auto& [d2, i, j] : pairs) {
    if (trackUsed[i] || retUsed[j]) continue;
    trackUsed[i] = retUsed[j] = 1;
    Track& tr = tracks_[i];
    // Standard Kalman update with H = [I 0] (Joseph form for a symmetric P).
    const Eigen::Matrix2d S = tr.P.topLeftCorner<2, 2>() + R;
    const Eigen::Matrix<double, 4, 2> K = tr.P.leftCols<2>() * S.inverse();
    tr.x += K * (scan[j].position - tr.x.head<2>());
    Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
    H(0, 0) = H(1, 1) = 1.0;
    const Eigen::Matrix4d IKH = Eigen::Matrix4d::Identity() - K * H;
    tr.P = IKH * tr.P * IKH.transpose() + K * R * K.transpose();
    tr.radius = std::max(tr.radius, scan[j].radius);
    tr.lastUpdate = t;
    if (++tr.hits >= params_.confirmHits) tr.confirmed = true;
    observeManoeuvre(tr, t);
    tr.updatePosition = tr.position();
    tr.updateSigma = std::sqrt(std::max(tr.P(0, 0), tr.P(1, 1)));
    tr.speedBound = tr.velocity().norm() + 2.0 * std::sqrt(std::max(tr.P(2, 2), tr.P(3, 3))) +
                    params_.speedMargin;
  }
  // Drop stale tracks: maxCoast after the last update while the sensor could see them,
  // maxCoastHidden while it could not. Then start new ones from the unmatched returns.
  for (std::size_t i = 0; i < tracks_.size(); ++i)
    if (trackUsed[i] || !inView || inView(tracks_[i].position())) tracks_[i].lastInView = t;
  tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                               [&](const Track& tr) {
                                 const double seenFor = tr.lastInView - tr.lastUpdate;
                                 if (seenFor > params_.maxCoast) return true;
                                 return t - tr.lastUpdate > params_.maxCoastHidden &&
                                        !(keep && tr.lastInView < t && keep(tr.position()));
                               }),
                tracks_.end());
  for (std::size_t j = 0; j < scan.size(); ++j) {
    if (retUsed[j]) continue;
    Track tr;
    tr.id = nextId_++;
    tr.x << scan[j].position, 0.0, 0.0;
    tr.P = Eigen::Matrix4d::Zero();
    tr.P(0, 0) = tr.P(1, 1) = r2;
    tr.P(2, 2) = tr.P(3, 3) = params_.initialSpeedStd * params_.initialSpeedStd;
    tr.radius = scan[j].radius;
    tr.lastUpdate = t;
    tr.lastInView = t;
    tr.updatePosition = scan[j].position;
    tr.updateSigma = params_.measurementNoise;
    tr.speedBound = 2.0 * params_.initialSpeedStd + params_.speedMargin;
    tr.hits = 1;
    tr.confirmed = params_.confirmHits <= 1;
    tracks_.push_back(tr);
  }
}

}  // namespace wmrnav
