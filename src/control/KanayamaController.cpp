#include "wmrnav/control/KanayamaController.h"

#include <algorithm>
#include <cmath>

#include "wmrnav/core/Error.h"

namespace wmrnav {

KanayamaController::KanayamaController(const RobotDescription& robot,
                                       const KanayamaOptions& options)
    : Controller(robot, options.tracker), options_(options) {
  const auto& o = options_;
  if (!(o.referenceSpeed > 0.0) || !(o.maxReferenceYawRate > 0.0) || !(o.Kx >= 0.0) ||
      !(o.Ky >= 0.0) || !(o.Ktheta >= 0.0) || !(o.curvaturePreview >= 0.0) || !(o.maxLead >= 0.0))
    throw InvalidArgument("KanayamaController: speeds must be positive, gains non-negative");
}

std::unique_ptr<Controller> KanayamaController::clone() const {
  auto c = std::make_unique<KanayamaController>(*this);
  c->reset();
  return c;
}

Twist KanayamaController::track(const Pose2& pose, const ReferencePath::Projection& proj,
                                double t) {
  const auto& o = options_;
  const ReferencePath& path = pathRef();
  const double kmax = path.maxAbsCurvature(proj.s, proj.s + o.curvaturePreview);
  const double vr =
      kmax > 0.0 ? std::min(o.referenceSpeed, o.maxReferenceYawRate / kmax) : o.referenceSpeed;
  const double dt = std::isfinite(lastT_) && t > lastT_ ? t - lastT_ : 0.0;
  lastT_ = t;
  refS_ = std::clamp(refS_ + vr * dt, proj.s, std::min(proj.s + o.maxLead, path.length()));
  const Pose2 ref = path.sample(refS_);
  const double wr = vr * path.curvature(refS_);
  // At the end the reference stops at the goal and x_e pulls the robot in.
  const Eigen::Vector2d e = pose.inverseTransform(ref.position());
  const double th = angleDiff(ref.yaw, pose.yaw);
  return Twist{vr * std::cos(th) + o.Kx * e.x(),
               wr + vr * (o.Ky * e.y() + o.Ktheta * std::sin(th))};
}

}  // namespace wmrnav
