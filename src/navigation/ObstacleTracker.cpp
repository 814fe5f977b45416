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
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
}

ObstacleTracker::ObstacleTracker(const TrackerParams& params) : params_(params) {}

void ObstacleTracker::propagate(Track& tr, double dt) const {
  if (!(dt > 0.0)) return;
  const Eigen::Matrix4d F = transition(dt);
  tr.x = F * tr.x;
  const double q = params_.accelNoise * params_.accelNoise;
  tr.P = F * tr.P * F.transpose() + processNoise(dt, q);
}

void ObstacleTracker::predictTo(double t) {
  if (!(t > t_)) return;
  for (Track& tr : tracks_) propagate(tr, t - t_);
  t_ = t;
}

Prediction ObstacleTracker::predict(const Track& track, double tau) const {
  Track tmp = track;
  propagate(tmp, std::max(0.0, tau));
  Prediction p;
  p.mean = tmp.x.head<2>();
  p.cov = tmp.P.topLeftCorner<2, 2>();
  return p;
}

void ObstacleTracker::update(double t, const std::vector<SensorReturn>& scan) {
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
  }
  // Drop stale tracks, then start new ones from the unmatched returns.
  tracks_.erase(
      std::remove_if(tracks_.begin(), tracks_.end(),
                     [&](const Track& tr) { return t - tr.lastUpdate > params_.maxCoast; }),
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
    tr.hits = 1;
    tr.confirmed = params_.confirmHits <= 1;
    tracks_.push_back(tr);
  }
}

}  // namespace wmrnav
