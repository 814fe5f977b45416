#include "wmrnav/ompl/ControlSetup.h"

#include <cmath>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/StateConversion.h"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace wmrnav {
namespace {
WheelSpeeds toWheels(const oc::Control* c) {
  const auto* v = c->as<oc::RealVectorControlSpace::ControlType>();
  return {v->values[0], v->values[1]};
}
void setWheels(oc::Control* c, const WheelSpeeds& w) {
  auto* v = c->as<oc::RealVectorControlSpace::ControlType>();
  v->values[0] = w.uR;
  v->values[1] = w.uL;
}
}  // namespace

DiffDriveStatePropagator::DiffDriveStatePropagator(const oc::SpaceInformationPtr& si,
                                                   const RobotDescription& robot)
    : oc::StatePropagator(si), drive_(robot) {}

void DiffDriveStatePropagator::propagate(const ob::State* state, const oc::Control* control,
                                         double duration, ob::State* result) const {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  const Pose2 p = drive_.stepExact({s->getX(), s->getY(), s->getYaw()}, toWheels(control), duration);
  // poseToState keeps OMPL's SO2 range [-pi, pi) (our wrap is (-pi, pi]) and leaves x, y
  // unclamped, so leaving the bounds stays detectable.
  poseToState(*si_->getStateSpace(), p, result);
}

std::shared_ptr<oc::SimpleSetup> makeControlSetup(std::shared_ptr<const Scene> scene,
                                                  const ControlSetupOptions& options,
                                                  std::shared_ptr<const CollisionWorld> world) {
  if (!scene) throw InvalidArgument("makeControlSetup: null scene");
  if (const std::string r = scene->invalidReason(); !r.empty())
    throw InvalidArgument("makeControlSetup: scene '" + scene->name + "': " + r);
  if (!world) world = std::make_shared<const CollisionWorld>(*scene);

  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0, scene->bounds.xmin);
  b.setHigh(0, scene->bounds.xmax);
  b.setLow(1, scene->bounds.ymin);
  b.setHigh(1, scene->bounds.ymax);
  space->setBounds(b);

  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  cb.setLow(-scene->robot.maxWheelSpeed);
  cb.setHigh(scene->robot.maxWheelSpeed);
  cspace->setBounds(cb);

  auto ss = std::make_shared<oc::SimpleSetup>(cspace);
  const oc::SpaceInformationPtr& si = ss->getSpaceInformation();
  ss->setStateValidityChecker(std::make_shared<FootprintValidityChecker>(si, scene, world));
  ss->setStatePropagator(std::make_shared<DiffDriveStatePropagator>(si, scene->robot));
  si->setPropagationStepSize(options.propagationStepSize);
  si->setMinMaxControlDuration(options.minControlDuration, options.maxControlDuration);
  if (scene->start && scene->goal) {
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    poseToState(*space, *scene->start, start.get());
    poseToState(*space, *scene->goal, goal.get());
    ss->setStartAndGoalStates(start, goal, options.goalThreshold);
  }
  return ss;
}

FuzzySteeringSampler::FuzzySteeringSampler(const oc::SpaceInformation* si,
                                           const RobotDescription& robot, const Gains& gains,
                                           unsigned int attempts, bool randomCandidate)
    : oc::DirectedControlSampler(si),
      csi_(si),
      flc_(robot, FuzzyController::defaultEngine(), gains),
      attempts_(std::max(1u, attempts)),
      randomCandidate_(randomCandidate) {}

unsigned int FuzzySteeringSampler::steer(oc::Control* control, const ob::State* source,
                                         ob::State* dest, double scale) {
  const auto& space = *csi_->getStateSpace();
  const Pose2 from = stateToPose(space, source);
  const Pose2 to = stateToPose(space, dest);
  FuzzyController::Errors e = FuzzyController::errors(to, from);
  // A smaller apparent distance makes the FLC turn more and drive less (situation S2/S4).
  e.d *= scale;
  const Twist cmd = flc_.fuzzyTwist(e);
  setWheels(control, flc_.drive().toWheelsSaturated(cmd));

  // Apply the control while it brings the robot closer to the target.
  const unsigned int maxSteps = csi_->getMaxControlDuration();
  ob::State* cur = csi_->allocState();
  ob::State* next = csi_->allocState();
  csi_->copyState(cur, source);
  double best = space.distance(cur, dest);
  unsigned int steps = 0;
  while (steps < maxSteps) {
    csi_->propagate(cur, control, 1, next);
    if (!csi_->isValid(next)) break;
    const double d = space.distance(next, dest);
    if (d >= best && steps >= csi_->getMinControlDuration()) break;
    best = std::min(best, d);
    std::swap(cur, next);
    ++steps;
  }
  csi_->copyState(dest, cur);
  csi_->freeState(cur);
  csi_->freeState(next);
  return steps;
}

unsigned int FuzzySteeringSampler::sampleTo(oc::Control* control, const ob::State* source,
                                            ob::State* dest) {
  const auto& space = *csi_->getStateSpace();
  ob::State* target = csi_->cloneState(dest);
  ob::State* bestState = csi_->allocState();
  oc::Control* trial = csi_->allocControl();
  unsigned int bestSteps = 0;
  double bestDist = std::numeric_limits<double>::infinity();
  auto consider = [&](unsigned int steps, const ob::State* reached) {
    const double d = space.distance(reached, target);
    if (steps > 0 && d < bestDist) {
      bestDist = d;
      bestSteps = steps;
      csi_->copyState(bestState, reached);
      csi_->copyControl(control, trial);
    }
  };
  ob::State* reached = csi_->allocState();
  for (unsigned int a = 0; a < attempts_; ++a) {
    const double scale = 1.0 / static_cast<double>(1u << (2 * a));  // 1, 1/4, 1/16, ...
    csi_->copyState(reached, target);
    const unsigned int steps = steer(trial, source, reached, scale);
    consider(steps, reached);
  }
  if (randomCandidate_) {
    // One random control as OMPL's SimpleDirectedControlSampler draws it: the fuzzy rules head
    // for the target, which alone explores poorly where the way there is not straight.
    if (!controlSampler_) controlSampler_ = csi_->allocControlSampler();
    controlSampler_->sample(trial);
    const unsigned int duration = csi_->getMinControlDuration() +
        rng_.uniformInt(0, static_cast<int>(csi_->getMaxControlDuration() - csi_->getMinControlDuration()));
    const unsigned int steps = csi_->propagateWhileValid(source, trial, duration, reached);
    consider(steps, reached);
  }
  if (bestSteps > 0) csi_->copyState(dest, bestState);
  csi_->freeState(reached);
  csi_->freeState(target);
  csi_->freeState(bestState);
  csi_->freeControl(trial);
  return bestSteps;
}

unsigned int FuzzySteeringSampler::sampleTo(oc::Control* control, const oc::Control*,
                                            const ob::State* source, ob::State* dest) {
  return sampleTo(control, source, dest);
}

oc::DirectedControlSamplerAllocator FuzzySteeringSampler::allocator(const RobotDescription& robot,
                                                                    const Gains& gains,
                                                                    bool randomCandidate) {
  return [robot, gains, randomCandidate](const oc::SpaceInformation* si) {
    return std::make_shared<FuzzySteeringSampler>(si, robot, gains, 2, randomCandidate);
  };
}

oc::PathControl toPathControl(const oc::SpaceInformationPtr& si, const SimResult& run,
                              double controlPeriod) {
  if (run.trace.empty()) throw InvalidArgument("toPathControl: the run has no recorded trace");
  if (!(controlPeriod > 0.0)) throw InvalidArgument("toPathControl: control period must be > 0");
  oc::PathControl path(si);
  const auto& space = *si->getStateSpace();
  ob::State* s = si->allocState();
  poseToState(space, run.trace.front().pose, s);
  path.append(s);
  const auto steps = static_cast<unsigned int>(std::lround(controlPeriod / si->getPropagationStepSize()));
  if (steps == 0 || std::abs(steps * si->getPropagationStepSize() - controlPeriod) > 1e-9)
    throw InvalidArgument("toPathControl: the control period must be a multiple of the "
                          "propagation step size");
  oc::Control* c = si->allocControl();
  ob::State* next = si->allocState();
  for (const auto& sample : run.trace) {
    setWheels(c, sample.applied);
    si->propagate(s, c, steps, next);
    path.append(next, c, steps * si->getPropagationStepSize());
    si->copyState(s, next);
  }
  si->freeState(s);
  si->freeState(next);
  si->freeControl(c);
  return path;
}

}  // namespace wmrnav
