#include "wmrnav/control/FuzzyController.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <mutex>

#include "wmrnav/core/DataDir.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {

FuzzyController::FuzzyController(const RobotDescription& robot,
                                 std::shared_ptr<const CompiledFuzzyEngine> engine,
                                 const Gains& gains, const FuzzyControllerOptions& options)
    : Controller(robot, options.tracker), engine_(std::move(engine)), options_(options) {
  if (!engine_) throw InvalidArgument("FuzzyController: null engine");
  const char* ins[3] = {"d_e", "theta_e", "vartheta_e"};
  const char* outs[2] = {"ds1", "ds2"};
  for (int i = 0; i < 3; ++i)
    if ((in_[i] = engine_->inputIndex(ins[i])) < 0)
      throw InvalidArgument("FuzzyController: engine '" + engine_->name() + "' has no input " +
                            ins[i]);
  for (int i = 0; i < 2; ++i)
    if ((out_[i] = engine_->outputIndex(outs[i])) < 0)
      throw InvalidArgument("FuzzyController: engine '" + engine_->name() + "' has no output " +
                            outs[i]);
  if (engine_->numInputs() != 3 || engine_->numOutputs() != 2)
    throw InvalidArgument("FuzzyController: engine must have exactly 3 inputs and 2 outputs");
  if (!(options_.lookahead > 0.0) || !std::isfinite(options_.lookahead))
    throw InvalidArgument("FuzzyController: lookahead must be positive");
  if (!(options_.referenceSpeed > 0.0) || !std::isfinite(options_.referenceSpeed))
    throw InvalidArgument("FuzzyController: referenceSpeed must be positive");
  setGains(gains);
}

std::string FuzzyController::configPath(const std::string& relative) {
  // Found relative to the running library (core/DataDir.h): no checkout path compiled in.
  return configDir() + "/" + relative;
}

std::shared_ptr<const CompiledFuzzyEngine> FuzzyController::defaultEngine() {
  // Function-local static: initialised once, thread-safe (C++11).
  static const std::shared_ptr<const CompiledFuzzyEngine> engine =
      std::make_shared<const CompiledFuzzyEngine>(
          CompiledFuzzyEngine::fromFllFile(configPath("fuzzy/path_tracker.fll")));
  return engine;
}

FuzzyController::Errors FuzzyController::errors(const Pose2& target, const Pose2& robot) {
  const Eigen::Vector2d local = robot.inverseTransform(target.position());  // (xi_e, eta_e)
  Errors e;
  e.d = local.norm();
  e.theta = angleDiff(target.yaw, robot.yaw);
  e.vartheta = e.d > 0.0 ? std::atan2(local.y(), local.x()) : 0.0;
  return e;
}

Twist FuzzyController::fuzzyTwist(const Errors& e) const {
  double in[3], out[2];
  const auto clampIn = [&](int idx, double v) {
    const auto& var = engine_->input(static_cast<std::size_t>(idx));
    return std::clamp(v, var.min, var.max);
  };
  in[in_[0]] = clampIn(in_[0], gains_.Kd * e.d);
  in[in_[1]] = clampIn(in_[1], gains_.Ktheta * e.theta);
  in[in_[2]] = clampIn(in_[2], gains_.Kvartheta * e.vartheta);
  engine_->evaluate(in, out);
  return Twist{gains_.Kv * engine_->calibrate(out_[0], out[out_[0]]),
               gains_.Komega * engine_->calibrate(out_[1], out[out_[1]])};
}

void FuzzyController::setGains(const Gains& g) {
  if (std::string r = g.invalidReason(); !r.empty()) throw InvalidArgument("FuzzyController: " + r);
  gains_ = g;
}

std::unique_ptr<Controller> FuzzyController::clone() const {
  auto c = std::make_unique<FuzzyController>(*this);
  c->reset();
  return c;
}

double FuzzyController::nominalSpeed() const {
  if (options_.curvatureFeedForward) return options_.referenceSpeed;
  return fuzzyTwist(Errors{options_.lookahead, 0.0, 0.0}).v;
}

double FuzzyController::profileSpeed(double curvature) const {
  const double v = options_.referenceSpeed;
  const double r = drive().wheelRadius(), L = drive().halfAxle();
  const double fastest = v * (1.0 + std::abs(curvature) * L) / r;
  return fastest > drive().maxWheelSpeed() ? v * drive().maxWheelSpeed() / fastest : v;
}

Twist FuzzyController::track(const Pose2& pose, const ReferencePath::Projection& proj, double) {
  const Pose2 target = pathRef().sampleExtended(proj.s + options_.lookahead);
  if (!options_.curvatureFeedForward) return fuzzyTwist(errors(target, pose));
  const Errors er = errors(target, pose), ef = errors(target, proj.pose);
  const Errors rel{std::hypot(pose.x - proj.pose.x, pose.y - proj.pose.y),
                   angleDiff(er.theta, ef.theta), angleDiff(er.vartheta, ef.vartheta)};
  const double v = profileSpeed(proj.curvature);
  return Twist{v, v * proj.curvature + fuzzyTwist(rel).omega};
}

double FuzzyController::alignRate(const Pose2&, double yawError) {
  return fuzzyTwist(Errors{0.0, yawError, 0.0}).omega;
}

}  // namespace wmrnav
