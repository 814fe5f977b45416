// Pure pursuit (Coulter 1992) with the speed regulation of Nav2's Regulated Pure Pursuit
// (Macenski et al. 2023): curvature-regulated linear speed, velocity-scaled look-ahead, rotate to
// the path heading on the spot when the carrot is far off the nose, final rotate-to-heading.
#pragma once

#include <memory>
#include <string>

#include "wmrnav/control/Controller.h"

namespace wmrnav {

struct PurePursuitOptions {
  double desiredSpeed = 0.5;  ///< [m/s] desired_linear_vel
  double lookahead = 0.6;     ///< [m] fixed look-ahead (when not velocity-scaled)
  bool velocityScaledLookahead = true;
  double lookaheadTime = 1.5;       ///< [s] look-ahead = |v| * time, clamped to [min, max]
  double minLookahead = 0.3;        ///< [m]
  double maxLookahead = 0.9;        ///< [m]
  double regulatedMinRadius = 0.9;  ///< [m] below this turning radius the speed is scaled down
  double regulatedMinSpeed = 0.25;  ///< [m/s] floor of the curvature regulation
  bool rotateToHeading = true;
  double rotateToHeadingMinAngle = 0.785;  ///< [rad] rotate in place beyond this carrot angle
  double rotateToHeadingRate = 1.8;        ///< [rad/s]
  TrackerOptions tracker;
};

class PurePursuit : public Controller {
 public:
  explicit PurePursuit(const RobotDescription& robot,
                       const PurePursuitOptions& options = PurePursuitOptions());

  std::string name() const override { return "pure_pursuit"; }
  std::unique_ptr<Controller> clone() const override;
  double nominalSpeed() const override { return options_.desiredSpeed; }
  const PurePursuitOptions& options() const { return options_; }

 protected:
  Twist track(const Pose2& pose, const ReferencePath::Projection& proj, double t) override;
  double alignRate(const Pose2& pose, double yawError) override;
  void onReset() override { lastSpeed_ = 0.0; }

 private:
  PurePursuitOptions options_;
  double lastSpeed_ = 0.0;  // for the velocity-scaled look-ahead
};

}  // namespace wmrnav
