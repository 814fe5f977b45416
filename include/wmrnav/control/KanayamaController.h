// Kanayama et al. (1990) "A stable tracking control method for an autonomous mobile robot":
//   v     = v_r cos(theta_e) + K_x x_e
//   omega = omega_r + v_r (K_y y_e + K_theta sin(theta_e))
// with (x_e, y_e) the reference point in the robot frame and theta_e = theta_r - theta. The
// reference posture is a virtual vehicle on the path: its arc length advances by v_r dt per tick
// (t from computeCommand), kept between the robot's projection and maxLead ahead of it, so a
// lagging robot is pulled along (x_e > 0) and a reference stuck at the projection (x_e = 0: no
// drive along a sharp, unsmoothed corner) cannot happen. v_r is the nominal speed reduced where
// the path curves (|v_r kappa| <= maxReferenceYawRate), omega_r = v_r kappa(s_ref).
#pragma once

#include <limits>
#include <memory>
#include <string>

#include "wmrnav/control/Controller.h"

namespace wmrnav {

struct KanayamaOptions {
  double referenceSpeed = 0.5;       ///< [m/s] v_r on straight parts
  double maxReferenceYawRate = 1.0;  ///< [rad/s] bounds v_r |kappa| on curves
  double curvaturePreview = 0.3;     ///< [m] v_r uses the max |kappa| this far ahead
  double maxLead = 0.3;              ///< [m] reference at most this far ahead of the projection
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
  void onReset() override { refS_ = 0.0, lastT_ = std::numeric_limits<double>::quiet_NaN(); }

 private:
  KanayamaOptions options_;
  double refS_ = 0.0;                                        // virtual vehicle's arc length
  double lastT_ = std::numeric_limits<double>::quiet_NaN();  // time of the previous tick
};

}  // namespace wmrnav
