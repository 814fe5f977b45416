// Kanayama et al. (1990) "A stable tracking control method for an autonomous mobile robot":
//   v     = v_r cos(theta_e) + K_x x_e
//   omega = omega_r + v_r (K_y y_e + K_theta sin(theta_e))
// with (x_e, y_e) the reference point in the robot frame and theta_e = theta_r - theta. The
// reference posture is the robot's projection onto the path (so x_e ~ 0 while tracking and
// drives the last approach once the projection reaches the end), v_r the nominal speed reduced
// where the path curves (|v_r kappa| <= maxReferenceYawRate), omega_r = v_r kappa(s).
#pragma once

#include <memory>
#include <string>

#include "wmrnav/control/Controller.h"

namespace wmrnav {

struct KanayamaOptions {
  double referenceSpeed = 0.5;       ///< [m/s] v_r on straight parts
  double maxReferenceYawRate = 1.0;  ///< [rad/s] bounds v_r |kappa| on curves
  double curvaturePreview = 0.3;     ///< [m] v_r uses the max |kappa| this far ahead
  double Kx = 10.0;                  ///< [1/s]
  double Ky = 25.0;                  ///< [1/m^2]
  double Ktheta = 10.0;              ///< [1/m] (critical damping: 2 sqrt(K_y))
  TrackerOptions tracker;
};

class KanayamaController : public Controller {
 public:
  explicit KanayamaController(const RobotDescription& robot,
                              const KanayamaOptions& options = KanayamaOptions());

  std::string name() const override { return "kanayama"; }
  std::unique_ptr<Controller> clone() const override;
  double nominalSpeed() const override { return options_.referenceSpeed; }
  const KanayamaOptions& options() const { return options_; }

 protected:
  Twist track(const Pose2& pose, const ReferencePath::Projection& proj, double t) override;

 private:
  KanayamaOptions options_;
};

}  // namespace wmrnav
