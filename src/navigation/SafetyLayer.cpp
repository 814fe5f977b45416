#include "wmrnav/navigation/SafetyLayer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace wmrnav {

SafetyLayer::SafetyLayer(const NavigatorOptions& options, const DiffDrive& drive,
                         const ObstacleTracker& tracker, TrackFilter planningTrack,
                         Fallback fallback)
    : o_(options),
      drive_(drive),
      tracker_(&tracker),
      planningTrack_(std::move(planningTrack)),
      fallback_(std::move(fallback)) {}

void SafetyLayer::predictForSafety(double t, const Pose2& pose) {
  safetyPred_.clear();
  const int n = static_cast<int>(std::ceil(o_.safetyHorizon / kSafetyStep - 1e-9));
  const double lag = t - tracker_->time();
  const double reachRobot = std::max(vnom_, drive_.robot().maxLinearSpeed()) * o_.safetyHorizon;
  for (const Track& tr : tracker_->tracks()) {
    if (!tr.confirmed) continue;
    const Prediction end = tracker_->predict(tr, lag + o_.safetyHorizon);
    const double speed = o_.usePrediction ? tr.velocity().norm() : 0.0;
    const double reach = reachRobot + speed * o_.safetyHorizon + o_.sigmaScale * end.sigma() +
                         end.manoeuvre + o_.safetyClearance;
    const Vec now = tracker_->predict(tr, lag).mean;
    if ((now - pose.position()).norm() - rr_ - tr.radius > reach) continue;
    SafetyPrediction sp;
    // Reachable disc: for a track the sensor sees, around its current estimate with its speed
    // (+ two sigma of it); for one coasting out of view, around where it was last seen, which
    // stays tight while the Gaussian prediction spreads (ObstacleTracker::reachRadius).
    const bool coasting = o_.tightCoastingReach && !planningTrack_(tr);
    sp.now = coasting ? tr.updatePosition : now;
    const double vmax = speed + 2.0 * std::sqrt(std::max(tr.P(2, 2), tr.P(3, 3)));
    for (int k = 1; k <= n; ++k) {
      const double tau = k * kSafetyStep;
      if (!o_.usePrediction) {
        // The current picture: the obstacle stays where it is seen.
        sp.mean.push_back(now);
        sp.radius.push_back(rr_ + tr.radius);
        sp.reach.push_back(std::numeric_limits<double>::infinity());
        continue;
      }
      const Prediction pr = tracker_->predict(tr, lag + tau);
      const double s2 = o_.sigmaScale * pr.sigma();
      sp.mean.push_back(pr.mean);
      sp.radius.push_back(rr_ + tr.radius + s2 + pr.manoeuvre);
      sp.reach.push_back(rr_ + tr.radius +
                         (coasting ? tracker_->reachRadius(tr, lag + tau) : s2 + vmax * tau));
    }
    safetyPred_.push_back(std::move(sp));
  }
}

double SafetyLayer::movingClearance(const Pose2& pose, const WheelSpeeds& applied,
                                    const WheelSpeeds& target, Pose2* end) const {
  double c = std::numeric_limits<double>::infinity();
  if (safetyPred_.empty() && !end) return c;
  Pose2 p = pose;
  WheelSpeeds w = applied;
  const std::size_t n = static_cast<std::size_t>(std::ceil(o_.safetyHorizon / kSafetyStep - 1e-9));
  for (std::size_t k = 0; k < n; ++k) {
    w = drive_.limitAcceleration(w, target, kSafetyStep);
    p = drive_.step(p, w, kSafetyStep);
    // The obstacle is in both the manoeuvre disc around the CV mean and its reachable disc,
    // so the larger of the two clearances still bounds the distance to it from below.
    for (const SafetyPrediction& sp : safetyPred_)
      c = std::min(c, std::max((p.position() - sp.mean[k]).norm() - sp.radius[k],
                               (p.position() - sp.now).norm() - sp.reach[k]));
  }
  if (end) *end = p;
  return c;
}

bool SafetyLayer::staticSafe(const Pose2& pose, double c0, const WheelSpeeds& applied,
                             const WheelSpeeds& cmd) const {
  // The command for one control step, then full braking: every swept motion free and every
  // pose at least staticClearance from the known obstacles (or no closer than now, when the
  // robot already is nearer than that).
  const double dt = 1.0 / o_.rate;
  const double need = std::min(o_.staticClearance, c0) - 1e-4;
  WheelSpeeds w = drive_.limitAcceleration(applied, cmd, dt);
  Pose2 a = pose;
  for (int i = 0; i < 1000; ++i) {
    const Pose2 b = drive_.step(a, w, dt);
    if (knownWorld_->motionInCollision(a, b) || knownWorld_->clearance(b, need + 0.01) < need)
      return false;
    if (w.uR == 0.0 && w.uL == 0.0) break;
    a = b;
    w = drive_.limitAcceleration(w, WheelSpeeds{}, dt);
  }
  return true;
}

WheelSpeeds SafetyLayer::filter(double t, const Pose2& pose, const WheelSpeeds& applied,
                                const WheelSpeeds& cmd, const Vec* planAhead) {
  const double dt = 1.0 / o_.rate;
  // Cheap static test first: nothing within the distance any footprint point can travel
  // during one step plus braking (point speed <= |v| + |omega| rr).
  auto travel = [&](const WheelSpeeds& w) {
    const WheelSpeeds w1 = drive_.limitAcceleration(applied, w, dt);
    const Twist tw = drive_.toTwist(w1);
    const double acc = drive_.robot().maxWheelAccel;
    const double tStop =
        std::isfinite(acc) ? std::max(std::abs(w1.uR), std::abs(w1.uL)) / acc : 0.0;
    return (std::abs(tw.v) + std::abs(tw.omega) * rr_) * (dt + tStop);
  };
  const double bound = travel(cmd) + o_.staticClearance + 0.05;
  const double c0 = knownWorld_->clearance(pose, std::max(bound, 1.0));
  predictForSafety(t, pose);
  const auto ok = [&](const WheelSpeeds& w, double* moving, Pose2* end) {
    *moving = movingClearance(pose, applied, w, end);
    if (*moving < o_.safetyClearance) return false;
    return c0 > travel(w) + o_.staticClearance + 0.05 || staticSafe(pose, c0, applied, w);
  };
  double mc = 0.0;
  const bool recovering = t < recoverUntil_;
  if (!recovering && ok(cmd, &mc, nullptr)) {
    heldSince_ = -1.0;
    return cmd;
  }
  ++interventions_;
  // Candidates: the command scaled down, and a (v, omega) grid from backing off to full speed.
  // Among the safe ones: closest to the command, and to where the plan wants the robot after
  // the horizon (so that a robot the layer has stopped, e.g. nose to a wall, backs out
  // instead of waiting for a command that never becomes safe).
  const Twist tc = drive_.toTwist(cmd);
  const bool haveCarrot = planAhead != nullptr;
  const Vec carrot = haveCarrot ? *planAhead : pose.position();
  std::vector<WheelSpeeds> cands{WheelSpeeds{}, WheelSpeeds{0.5 * cmd.uR, 0.5 * cmd.uL},
                                 WheelSpeeds{0.25 * cmd.uR, 0.25 * cmd.uL}};
  for (double fv : {-0.5, -0.25, 0.0, 0.25, 0.5, 0.75, 1.0})
    for (double om : {0.0, -0.4, 0.4, -0.8, 0.8, -1.6, 1.6})
      cands.push_back(drive_.toWheelsSaturated(Twist{fv * vnom_, om}));
  const WheelSpeeds* best = nullptr;
  double bestCost = std::numeric_limits<double>::infinity();
  const WheelSpeeds* fallbackBest = nullptr;
  double fallbackClear = -std::numeric_limits<double>::infinity();
  for (const WheelSpeeds& w : cands) {
    double m = 0.0;
    Pose2 end;
    if (ok(w, &m, &end)) {
      const Twist tw = drive_.toTwist(w);
      double cost =
          std::abs(tw.v - tc.v) / std::max(vnom_, 1e-3) + 0.25 * std::abs(tw.omega - tc.omega);
      if (haveCarrot)
        cost += (end.position() - carrot).norm() / std::max(vnom_ * o_.safetyHorizon, 1e-3);
      if (recovering) cost -= 100.0 * knownWorld_->clearance(end, 1.0);
      if (cost < bestCost) bestCost = cost, best = &w;
    } else if (m > fallbackClear &&
               (c0 > travel(w) + o_.staticClearance + 0.05 || staticSafe(pose, c0, applied, w))) {
      fallbackClear = m, fallbackBest = &w;
    }
  }
  if (best) {
    const Twist tb = drive_.toTwist(*best);
    const bool held = std::abs(tb.v) < 0.02 && std::abs(tb.omega) < 0.05 &&
                      (std::abs(tc.v) > 0.05 || std::abs(tc.omega) > 0.1);
    if (!held || recovering) {
      heldSince_ = -1.0;
    } else if (heldSince_ < 0.0) {
      heldSince_ = t;
    } else if (t - heldSince_ > kStuckTime) {
      fallback_("safety layer: robot held still while the tracker asks to move: backed off", t);
      recoverUntil_ = t + kRecoveryTime;
      heldSince_ = -1.0;
    }
    return *best;
  }
  fallback_(
      "safety layer: no motion keeps the predicted clearance to the moving obstacles; drove the "
      "statically safe one with the largest",
      t);
  if (fallbackBest) return *fallbackBest;
  fallback_("safety layer: no statically safe motion found; braking", t);
  return WheelSpeeds{};
}

}  // namespace wmrnav
