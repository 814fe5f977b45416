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
// fuzzy_ff (options.curvatureFeedForward, our extension): v = profileSpeed(kappa(s)) and
// omega = v kappa(s) + K_omega ds2, with the FLC fed the errors of the robot RELATIVE to an
// on-path robot at its projection: d_e = distance to the foot point, theta_e and vartheta_e =
// the robot's minus the foot pose's (both against the same look-ahead target). On the path all
// three are 0 and the correction vanishes, so the feed-forward alone follows the curvature.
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
  /// `fuzzy_ff` (our extension, not the paper's controller): v = the reference speed profile,
  /// omega = v kappa(s) + the fuzzy correction (see FuzzyController::track).
  bool curvatureFeedForward = false;
  double referenceSpeed = 0.5;  ///< [m/s] fuzzy_ff's speed on straight parts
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

  std::string name() const override { return options_.curvatureFeedForward ? "fuzzy_ff" : "fuzzy"; }
  std::unique_ptr<Controller> clone() const override;
  /// fuzzy: K_v times the calibrated ds1 on a straight path with the robot on it
  /// (d_e = lookahead); fuzzy_ff: referenceSpeed.
  double nominalSpeed() const override;
  /// fuzzy_ff's speed profile: referenceSpeed, lowered where the ideal wheel speeds
  /// v (1 +- kappa L) / r would exceed the wheel limit (the simulator's ideal, saturated).
  double profileSpeed(double curvature) const;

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
