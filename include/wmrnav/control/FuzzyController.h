// The paper's Mamdani fuzzy path tracker (sections 5-6, Table 2), defined in an FLL file
// (config/fuzzy/path_tracker.fll) and run through CompiledFuzzyEngine.
//
// Target point: the path pose one look-ahead distance (arc length) ahead of the robot's
// projection, continued straight past the goal, so the robot follows the path instead of cutting
// to the goal and keeps its speed to the end (the approach limit of Controller slows it down).
// Inputs (eq. 31), target (x_d, y_d, theta_d), robot (x_r, y_r, theta_r):
//   (xi_e, eta_e) = target in the robot frame, d_e = |(xi_e, eta_e)|,
//   theta_e = wrap(theta_d - theta_r), vartheta_e = atan2(eta_e, xi_e),
// scaled by K_d, K_theta, K_vartheta and clamped to the FLL universes. Outputs ds1 (linear) and
// ds2 (angular) are calibrated (CompiledFuzzyEngine::calibrate) and scaled by K_v, K_omega.
// At the goal the yaw is aligned by the same rule base with d_e = 0 (situation S2: ds1 -> 0, ds2
// follows theta_e).
#pragma once

#include <memory>
#include <string>

#include "wmrnav/control/Controller.h"
#include "wmrnav/control/FuzzyEngine.h"
#include "wmrnav/control/Gains.h"

namespace wmrnav {

struct FuzzyControllerOptions {
  double lookahead = 0.5;  ///< [m] arc length from the projection to the target point
  TrackerOptions tracker;
};

class FuzzyController : public Controller {
 public:
  /// Normalised-free physical errors of eq. (31).
  struct Errors {
    double d = 0.0;         ///< d_e [m]
    double theta = 0.0;     ///< theta_e [rad]
    double vartheta = 0.0;  ///< vartheta_e [rad]
  };

  /// `engine` must have exactly the inputs d_e, theta_e, vartheta_e and the outputs ds1, ds2
  /// (any order);
  /// throws InvalidArgument otherwise, or for invalid gains/options. The engine is shared and
  /// immutable, so many controllers (threads) may use one.
  FuzzyController(const RobotDescription& robot, std::shared_ptr<const CompiledFuzzyEngine> engine,
                  const Gains& gains = Gains(),
                  const FuzzyControllerOptions& options = FuzzyControllerOptions());

  /// The default tracker, config/fuzzy/path_tracker.fll, loaded once per process (thread-safe).
  /// The config directory is $WMRNAV_CONFIG_DIR if set, else share/wmrnav/config (core/DataDir.h).
  static std::shared_ptr<const CompiledFuzzyEngine> defaultEngine();
  /// Path of a file under the config directory (see defaultEngine()).
  static std::string configPath(const std::string& relative);

  /// Eq. (31).
  static Errors errors(const Pose2& target, const Pose2& robot);
  /// Fuzzy twist for given physical errors (gains and calibration applied).
  Twist fuzzyTwist(const Errors& e) const;

  void setGains(const Gains& g);
  const Gains& gains() const { return gains_; }
  const FuzzyControllerOptions& options() const { return options_; }
  const CompiledFuzzyEngine& engine() const { return *engine_; }

  std::string name() const override { return "fuzzy"; }
  std::unique_ptr<Controller> clone() const override;
  /// K_v times the calibrated ds1 on a straight path with the robot on it (d_e = lookahead).
  double nominalSpeed() const override;

 protected:
  Twist track(const Pose2& pose, const ReferencePath::Projection& proj, double t) override;
  double alignRate(const Pose2& pose, double yawError) override;

 private:
  std::shared_ptr<const CompiledFuzzyEngine> engine_;
  Gains gains_;
  FuzzyControllerOptions options_;
  int in_[3];   // engine input index of d_e, theta_e, vartheta_e
  int out_[2];  // engine output index of ds1, ds2
};

}  // namespace wmrnav
