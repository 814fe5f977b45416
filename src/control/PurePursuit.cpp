#include "wmrnav/control/PurePursuit.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Error.h"

namespace wmrnav {

PurePursuit::PurePursuit(const RobotDescription& robot, const PurePursuitOptions& options)
    : Controller(robot, options.tracker), options_(options) {
  const auto& o = options_;
  if (!(o.desiredSpeed > 0.0) || !(o.lookahead > 0.0) || !(o.minLookahead > 0.0) ||
      !(o.maxLookahead >= o.minLookahead) || !(o.lookaheadTime > 0.0) ||
      !(o.regulatedMinRadius > 0.0) || !(o.rotateToHeadingRate > 0.0))
    throw InvalidArgument("PurePursuit: speeds, look-aheads and radii must be positive");
}

std::unique_ptr<Controller> PurePursuit::clone() const {
  auto c = std::make_unique<PurePursuit>(*this);
  c->reset();
  return c;
}

Twist PurePursuit::track(const Pose2& pose, const ReferencePath::Projection& proj, double) {
  const auto& o = options_;
  const double ld = o.velocityScaledLookahead ? std::clamp(std::abs(lastSpeed_) * o.lookaheadTime,
                                                           o.minLookahead, o.maxLookahead)
                                              : o.lookahead;
  const Pose2 carrot = pathRef().sampleExtended(proj.s + ld);
  const Eigen::Vector2d c = pose.inverseTransform(carrot.position());
  const double angle = std::atan2(c.y(), c.x());
  Twist tw;
  if (o.rotateToHeading && std::abs(angle) > o.rotateToHeadingMinAngle) {
    tw = Twist{0.0, std::copysign(o.rotateToHeadingRate, angle)};
    lastSpeed_ = 0.0;
    return tw;
  }
  const double d2 = c.squaredNorm();
  const double kappa = d2 > 1e-12 ? 2.0 * c.y() / d2 : 0.0;  // Coulter's arc through the carrot
  double v = o.desiredSpeed;
  // Nav2 RPP curvature heuristic: v *= radius / r_min below r_min, floored at min speed.
  const double radius = std::abs(kappa) > 1e-9 ? 1.0 / std::abs(kappa) : INFINITY;
  if (radius < o.regulatedMinRadius)
    v = std::max(v * radius / o.regulatedMinRadius, std::min(o.regulatedMinSpeed, v));
  tw = Twist{v, v * kappa};
  lastSpeed_ = v;
  return tw;
}

double PurePursuit::alignRate(const Pose2&, double yawError) {
  // Nav2 rotates at a fixed rate; a proportional tail avoids overshooting the tolerance band.
  const TrackerOptions& t = trackerOptions();
  return std::clamp(t.alignGain * yawError, -options_.rotateToHeadingRate,
                    options_.rotateToHeadingRate);
}

}  // namespace wmrnav
