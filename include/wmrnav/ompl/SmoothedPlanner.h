// Any OMPL planner followed by path post-processing, as one ob::Planner, so that "RRTConnect",
// "RRTConnect + simplification" and "RRTConnect + B-spline" are separate planners a benchmark
// can compare on equal terms. The reported planning time (Benchmark's "time") covers the inner
// planner and the post-processing; the post-processing share is available as
// lastPostProcessTime() (the runner logs it as "smoothing time").
//
// Registered (PlannerRegistry) as the wrappers "wmrnav::Smoothed(<inner>)" (B-spline) and
// "wmrnav::Simplified(<inner>)" (OMPL PathSimplifier::simplifyMax); parameters `simplify` and
// `bspline` switch each step, and the inner planner's parameters are available unprefixed.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <string>
#include <vector>

#include "wmrnav/ompl/StateConversion.h"  // pathToPoses / posesToPath (moved there)
#include "wmrnav/scene/Pose2.h"
#include "wmrnav/smoothing/BSplineSmoother.h"

namespace wmrnav {

class SmoothedPlanner : public ompl::base::Planner {
 public:
  struct Options {
    bool simplify = false;  ///< OMPL PathSimplifier::simplifyMax first
    bool bspline = true;    ///< then wmrnav's B-spline smoother (needs the footprint checker)
  };

  SmoothedPlanner(const ompl::base::SpaceInformationPtr& si, ompl::base::PlannerPtr inner,
                  Options options);
  SmoothedPlanner(const ompl::base::SpaceInformationPtr& si, ompl::base::PlannerPtr inner);

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  void getPlannerData(ompl::base::PlannerData& data) const override;
  void checkValidity() override;

  const ompl::base::PlannerPtr& inner() const { return inner_; }
  const Options& options() const { return options_; }
  void setSimplify(bool v) { options_.simplify = v; }
  bool getSimplify() const { return options_.simplify; }
  void setBSpline(bool v) { options_.bspline = v; }
  bool getBSpline() const { return options_.bspline; }

  /// Seconds spent post-processing in the last solve() (0 when nothing was found).
  double lastPostProcessTime() const { return lastPostTime_; }
  /// Whether the last solve's post-processing kept the result (false = the inner planner's path
  /// was returned unchanged because smoothing failed or made it invalid).
  bool lastPostProcessApplied() const { return lastApplied_; }
  /// The clearance margin [m] the last B-spline smoothing kept (SmoothingResult::
  /// clearanceMargin; 0 when it did not run or keep_clearance is 0).
  double lastClearanceMargin() const { return lastMargin_; }
  /// The end-turn threshold the smoother uses [rad]: bspline_end_turn_threshold when set, else
  /// 0 (end turns on the spot stay turns: a shortest path) when the inner planner has no
  /// clearance cost (parameter clearance_weight absent or 0), 2 pi / 3 (the curve honours end
  /// yaws within it, as the pipeline) when it has one.
  double endTurnThreshold() const;

 private:
  /// Sets one smoother option, validated (std::invalid_argument for a bad value).
  void setSmootherOption(double BSplineSmootherOptions::*field, double v);

  ompl::base::PlannerPtr inner_;
  Options options_;
  /// Parameters bspline_order, bspline_shortcut, bspline_heading_distance,
  /// bspline_keep_clearance, bspline_keep_clearance_cap, bspline_end_turn_threshold (auto until
  /// set: endTurnThreshold()).
  BSplineSmootherOptions smoother_;
  bool endTurnAuto_ = true;
  double lastPostTime_ = 0.0;
  bool lastApplied_ = false;
  double lastMargin_ = 0.0;
};

}  // namespace wmrnav
