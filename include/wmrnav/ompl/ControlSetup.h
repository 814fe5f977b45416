// The OMPL control layer for the differential-drive robot: SE2 states, 2-D wheel-speed controls
// (u_R, u_L) bounded by the robot's limit, eq. (21) as the state propagator, and the footprint
// validity checker — so OMPL's kinodynamic planners (oc::RRT, oc::KPIECE1, oc::SST) plan with
// the robot's real kinematics. FuzzySteeringSampler (below) lets them steer with the fuzzy tracker.
#pragma once

#include <memory>
#include <ompl/control/DirectedControlSampler.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/util/RandomNumbers.h>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/robot/DiffDrive.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

/// ompl::control::StatePropagator for eq. (21): wheel speeds held constant over the duration,
/// integrated with the exact arc solution (so propagation is exact, whatever the step size).
class DiffDriveStatePropagator : public ompl::control::StatePropagator {
 public:
  DiffDriveStatePropagator(const ompl::control::SpaceInformationPtr& si, const RobotDescription& robot);
  void propagate(const ompl::base::State* state, const ompl::control::Control* control,
                 double duration, ompl::base::State* result) const override;
  bool canPropagateBackward() const override { return true; }
  const DiffDrive& drive() const { return drive_; }

 private:
  DiffDrive drive_;
};

struct ControlSetupOptions {
  double propagationStepSize = 0.05;  ///< [s] the validity-checking resolution of propagation
  unsigned int minControlDuration = 1;   ///< in propagation steps
  unsigned int maxControlDuration = 40;  ///< in propagation steps (2 s at 0.05 s)
  double goalThreshold = 0.3;  ///< SE2 distance to the goal counted as reached
};

/// A ready oc::SimpleSetup for the scene's robot: SE2 bounded by the scene, controls
/// [-u_max, u_max]^2, DiffDriveStatePropagator, FootprintValidityChecker, start/goal from the scene.
std::shared_ptr<ompl::control::SimpleSetup> makeControlSetup(
    std::shared_ptr<const Scene> scene, const ControlSetupOptions& options = {},
    std::shared_ptr<const CollisionWorld> world = nullptr);

/// A DirectedControlSampler that steers with the fuzzy tracker: the FLC's inputs (eq. 31) are
/// computed from the source state toward the target state, its (v, omega) command becomes wheel
/// speeds (saturated, curvature kept), and the control is applied for as many propagation steps
/// as bring the robot closer to the target (stopping at the first invalid state). Candidates:
/// `attempts` distance scalings of the FLC inputs (1, 1/4, ...: a smaller apparent distance turns
/// harder), plus — unless disabled — one random control as OMPL's SimpleDirectedControlSampler
/// draws it; the candidate ending closest to the target wins. The random candidate keeps RRT's
/// exploration where heading straight for samples is poor (docs/BENCHMARKS.md compares both).
class FuzzySteeringSampler : public ompl::control::DirectedControlSampler {
 public:
  FuzzySteeringSampler(const ompl::control::SpaceInformation* si, const RobotDescription& robot,
                       const Gains& gains = Gains(), unsigned int attempts = 2,
                       bool randomCandidate = true);

  unsigned int sampleTo(ompl::control::Control* control, const ompl::base::State* source,
                        ompl::base::State* dest) override;
  unsigned int sampleTo(ompl::control::Control* control, const ompl::control::Control* previous,
                        const ompl::base::State* source, ompl::base::State* dest) override;

  /// Allocator for oc::SpaceInformation::setDirectedControlSamplerAllocator.
  static ompl::control::DirectedControlSamplerAllocator allocator(const RobotDescription& robot,
                                                                  const Gains& gains = Gains(),
                                                                  bool randomCandidate = true);

 private:
  unsigned int steer(ompl::control::Control* control, const ompl::base::State* source,
                     ompl::base::State* dest, double scale);
  const ompl::control::SpaceInformation* csi_;
  FuzzyController flc_;
  unsigned int attempts_;
  bool randomCandidate_;
  ompl::control::ControlSamplerPtr controlSampler_;
  ompl::RNG rng_;
};

/// The executed trajectory of a tracking run as an oc::PathControl: the applied wheel speeds of
/// every control period, re-propagated from the first pose with the SpaceInformation's propagator
/// so that PathControl::check() holds exactly (durations are the control period).
ompl::control::PathControl toPathControl(const ompl::control::SpaceInformationPtr& si,
                                         const SimResult& run, double controlPeriod);

}  // namespace wmrnav
