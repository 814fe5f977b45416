#include "wmrnav/tuning/TrackingCost.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/geometry/BSpline.h"

namespace wmrnav {

ReferencePath bsplineReferencePath(const std::vector<Eigen::Vector2d>& controlPoints, int order,
                                   double spacing) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw InvalidArgument("bsplineReferencePath: spacing must be positive");
  const BSpline spline(order, controlPoints);
  const double length = spline.length();
  if (!(length > 0.0)) throw InvalidArgument("bsplineReferencePath: curve has zero length");
  const int n = std::max(2, static_cast<int>(std::ceil(length / spacing)) + 1);
  std::vector<Pose2> poses;
  poses.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double s = length * i / (n - 1);
    const double t = spline.parameterAtLength(s);
    const BSpline::Point p = spline.evaluate(t);
    poses.push_back(Pose2{p.x(), p.y(), spline.heading(t)});
  }
  return ReferencePath(std::move(poses));
}

TrackingCase makeTrackingCase(const std::string& name, std::shared_ptr<const Scene> scene,
                              ReferencePath path) {
  TrackingCase c;
  c.name = name;
  c.path = std::make_shared<const ReferencePath>(std::move(path));
  if (scene) {
    c.robot = scene->robot;
    c.world = std::make_shared<const CollisionWorld>(*scene);
    const auto& poses = c.path->poses();
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const bool bad = !c.world->isValid(poses[i]) ||
                       (i + 1 < poses.size() && c.world->motionInCollision(poses[i], poses[i + 1]));
      if (bad) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "tracking case '%s': reference path collides or leaves the bounds of scene "
                      "'%s' at s = %.2f m (%.2f, %.2f)",
                      name.c_str(), scene->name.c_str(), c.path->arcLength(i), poses[i].x,
                      poses[i].y);
        throw GeometryError(buf);
      }
    }
  }
  c.scene = std::move(scene);
  return c;
}

TrackingCost::TrackingCost(std::vector<TrackingCase> cases, TrackingCostWeights weights,
                           TrackingSimSettings sim)
    : cases_(std::move(cases)), weights_(weights), sim_(sim) {
  if (cases_.empty()) throw InvalidArgument("TrackingCost: no cases");
  for (const auto& c : cases_)
    if (!c.path) throw InvalidArgument("TrackingCost: case '" + c.name + "' has no path");
  for (double w : {weights_.wheelSpeed, weights_.crossTrack, weights_.maxCrossTrack, weights_.time,
                   weights_.collision, weights_.timeout, weights_.notReached, weights_.remaining})
    if (!(w >= 0.0) || !std::isfinite(w))
      throw InvalidArgument("TrackingCost: weights must be finite and >= 0");
  if (!(sim_.rate > 0) || !(sim_.referenceSpeed > 0) || !(sim_.timeoutFactor >= 1.0) ||
      !(sim_.timeoutSlack >= 0) || !(sim_.goalPositionTolerance > 0) ||
      !(sim_.goalYawTolerance > 0))
    throw InvalidArgument("TrackingCost: invalid simulation settings");
}

SimOptions TrackingCost::simOptions(const TrackingCase& c) const {
  SimOptions o;
  o.rate = sim_.rate;
  o.timeout = sim_.timeoutFactor * c.path->length() / sim_.referenceSpeed + sim_.timeoutSlack;
  o.goalPositionTolerance = sim_.goalPositionTolerance;
  o.goalYawTolerance = sim_.goalYawTolerance;
  o.nominalSpeed = sim_.referenceSpeed;
  o.recordTrace = false;
  o.stopOnCollision = true;
  o.abortCrossTrack = sim_.abortCrossTrack;
  o.abortStallTime = sim_.abortStallTime;
  o.disturbances = sim_.disturbances;
  // Per-case stream from the case's name, so a case sees the same noise in any set or order.
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char ch : c.name) h = (h ^ ch) * 1099511628211ULL;
  o.disturbances.seed = sim_.disturbances.seed ^ h;
  return o;
}

double TrackingCost::caseCost(const TrackingMetrics& m, double referenceTime,
                              double pathLength) const {
  const double timeout =
      sim_.timeoutFactor * referenceTime + sim_.timeoutSlack;  // same as simOptions()
  const double t = m.success && std::isfinite(m.timeToGoal) ? m.timeToGoal : timeout;
  double cost = weights_.objective == CostObjective::kWheelSpeed
                    ? m.rmsWheelSpeedError
                    : weights_.wheelSpeed * m.rmsWheelSpeedError +
                          weights_.crossTrack * m.rmsCrossTrack +
                          weights_.maxCrossTrack * m.maxCrossTrack +
                          weights_.time * std::max(0.0, t / referenceTime - 1.0);
  if (!m.success) {
    if (m.collided || m.leftBounds)
      cost += weights_.collision;
    else if (m.timedOut)
      cost += weights_.timeout;
    else
      cost += weights_.notReached;
    cost += weights_.remaining * std::min(1.0, m.finalPositionError / pathLength);
  }
  return std::isfinite(cost) ? cost : weights_.collision + weights_.timeout + weights_.remaining;
}

std::vector<CaseOutcome> TrackingCost::evaluate(const ControllerMaker& make) const {
  std::vector<CaseOutcome> out;
  out.reserve(cases_.size());
  for (const auto& c : cases_) {
    std::unique_ptr<Controller> ctrl = make(c.robot);
    if (!ctrl) throw InvalidArgument("TrackingCost: controller maker returned null");
    CaseOutcome o;
    o.name = c.name;
    const SimOptions opt = simOptions(c);
    o.metrics = c.world ? simulate(*c.world, *c.path, *ctrl, opt) : simulate(*c.path, *ctrl, opt);
    o.referenceTime = c.path->length() / sim_.referenceSpeed;
    o.cost = caseCost(o.metrics, o.referenceTime, c.path->length());
    out.push_back(o);
  }
  return out;
}

double TrackingCost::cost(const ControllerMaker& make) const {
  double sum = 0.0;
  for (const auto& o : evaluate(make)) sum += o.cost;
  return sum / static_cast<double>(cases_.size());
}

}  // namespace wmrnav
