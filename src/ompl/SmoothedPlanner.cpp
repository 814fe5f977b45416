#include "wmrnav/ompl/SmoothedPlanner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathSimplifier.h>

#include <chrono>
#include <stdexcept>

#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace wmrnav {

SmoothedPlanner::SmoothedPlanner(const ob::SpaceInformationPtr& si, ob::PlannerPtr inner,
                                 Options options)
    : ob::Planner(si, "Smoothed"), inner_(std::move(inner)), options_(options) {
  if (!inner_) throw InvalidArgument("SmoothedPlanner: null inner planner");
  if (inner_->getSpaceInformation() != si)
    throw InvalidArgument("SmoothedPlanner: inner planner '" + inner_->getName() +
                          "' uses another SpaceInformation");
  setName(std::string(options_.bspline ? "Smoothed" : "Simplified") + "(" + inner_->getName() +
          ")");
  specs_ = inner_->getSpecs();
  // bspline_end_turn_threshold defaults to "auto" (endTurnThreshold()): for a shortest path the
  // input's turns on the spot at its very start and end stay turns, because honouring the start
  // / goal yaw with the curve makes it leave along the yaw for up to headingDistance and swing
  // back (issue 12: +0.7 % to +2.3 % over a taut any-angle input on the shipped scenes and ROS
  // queries, where the raw path costs no length for the turn); with the inner planner's clearance
  // cost on, the smoother's own 2 pi / 3, as the pipeline: a rectangle turning on the spot in a
  // tight spot sweeps its corners near the walls (Bench-MR warehouse #4: 0.051 m against the
  // curve's 0.173 m), and clearance is what was asked for.
  // Post-processing needs the path in state order; approximate solutions pass through as well.
  declareParam<bool>("simplify", this, &SmoothedPlanner::setSimplify, &SmoothedPlanner::getSimplify,
                     "0,1");
  declareParam<bool>("bspline", this, &SmoothedPlanner::setBSpline, &SmoothedPlanner::getBSpline,
                     "0,1");
  params_.declareParam<int>(
      "bspline_order", [this](int k) { smoother_.order = k; }, [this] { return smoother_.order; });
  params_["bspline_order"].setRangeSuggestion("3:1:6");
  params_.declareParam<bool>(
      "bspline_shortcut", [this](bool b) { smoother_.shortcut = b; },
      [this] { return smoother_.shortcut; });
  params_["bspline_shortcut"].setRangeSuggestion("0,1");
  params_.declareParam<double>(
      "bspline_heading_distance", [this](double d) { smoother_.headingDistance = d; },
      [this] { return smoother_.headingDistance; });
  params_["bspline_heading_distance"].setRangeSuggestion("0.:0.1:5.");
  // Keep clearance (issue 12): the fraction of the inner path's clearance the curve keeps, and
  // its cap [m]; validated by the smoother (a bad value makes setParam fail).
  params_.declareParam<double>(
      "bspline_keep_clearance",
      [this](double k) { setSmootherOption(&BSplineSmootherOptions::keepClearance, k); },
      [this] { return smoother_.keepClearance; });
  params_["bspline_keep_clearance"].setRangeSuggestion("0.:0.1:1.");
  params_.declareParam<double>(
      "bspline_keep_clearance_cap",
      [this](double c) { setSmootherOption(&BSplineSmootherOptions::keepClearanceCap, c); },
      [this] { return smoother_.keepClearanceCap; });
  params_["bspline_keep_clearance_cap"].setRangeSuggestion("0.:0.05:1.");
  // End turns on the spot larger than this [rad] stay turns (0: all; inf: the curve honours
  // every end yaw). Validated by the smoother.
  params_.declareParam<double>(
      "bspline_end_turn_threshold",
      [this](double t) {
        setSmootherOption(&BSplineSmootherOptions::endTurnThreshold, t);
        endTurnAuto_ = false;
      },
      [this] { return endTurnThreshold(); });
  params_["bspline_end_turn_threshold"].setRangeSuggestion("0.:0.1:3.2");
  // The inner planner's parameters, unprefixed, so configs read like the inner planner's.
  params_.include(inner_->params());
  plannerProgressProperties_ = inner_->getPlannerProgressProperties();
}

SmoothedPlanner::SmoothedPlanner(const ob::SpaceInformationPtr& si, ob::PlannerPtr inner)
    : SmoothedPlanner(si, std::move(inner), Options{}) {}

void SmoothedPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  inner_->setProblemDefinition(pdef);
}

void SmoothedPlanner::checkValidity() {
  ob::Planner::checkValidity();
  inner_->checkValidity();
}

void SmoothedPlanner::setup() {
  ob::Planner::setup();
  if (!inner_->isSetup()) inner_->setup();
}

void SmoothedPlanner::clear() {
  ob::Planner::clear();
  inner_->clear();
  lastPostTime_ = 0.0;
  lastApplied_ = false;
  lastMargin_ = 0.0;
}

void SmoothedPlanner::setSmootherOption(double BSplineSmootherOptions::*field, double v) {
  BSplineSmootherOptions o = smoother_;
  o.*field = v;
  try {
    BSplineSmoother check(o);  // validates
  } catch (const Error& e) {
    // std::invalid_argument: OMPL's ParamSet turns it into setParam() == false.
    throw std::invalid_argument(std::string("wmrnav::SmoothedPlanner: ") + e.what());
  }
  smoother_ = o;
}

double SmoothedPlanner::endTurnThreshold() const {
  if (!endTurnAuto_) return smoother_.endTurnThreshold;
  // An inner planner without the parameter (OMPL's) plans shortest paths.
  std::string w;
  const bool clearanceCost = inner_->params().hasParam("clearance_weight") &&
                             inner_->params().getParam("clearance_weight", w) && std::stod(w) > 0.0;
  return clearanceCost ? BSplineSmootherOptions{}.endTurnThreshold : 0.0;
}

void SmoothedPlanner::getPlannerData(ob::PlannerData& data) const { inner_->getPlannerData(data); }

namespace {
// B-spline smoothing against the footprint checker's CollisionWorld. False (path untouched) when
// the space has no wmrnav checker or the smoother could not prove its result collision-free.
bool bsplineSmooth(const ob::SpaceInformationPtr& si, const BSplineSmootherOptions& options,
                   og::PathGeometric& path, int& fallbacks, double& margin) {
  const FootprintValidityChecker* checker = footprintChecker(*si);
  if (!checker || path.getStateCount() < 2) return false;
  const std::vector<Pose2> raw = pathToPoses(path);
  SmoothingResult r;
  try {
    r = BSplineSmoother(options).smooth(raw, checker->world());
  } catch (const Error&) {
    return false;
  }
  if (!r.valid || r.path.size() < 2) return false;
  fallbacks = r.fallbackStretches;
  margin = r.clearanceMargin;
  // The ends are the input's own states (bit-exact), so OMPL's goal test sees the same goal.
  r.path.front() = raw.front();
  r.path.back() = raw.back();
  path = posesToPath(si, r.path);
  return true;
}
}  // namespace

ob::PlannerStatus SmoothedPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  lastPostTime_ = 0.0;
  lastApplied_ = false;
  lastMargin_ = 0.0;
  if (!isSetup()) setup();
  const ob::PlannerStatus status = inner_->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION &&
      status != ob::PlannerStatus::APPROXIMATE_SOLUTION)
    return status;
  const ob::PathPtr best = pdef_->getSolutionPath();
  const auto* geo = dynamic_cast<const og::PathGeometric*>(best.get());
  if (!geo || geo->getStateCount() < 2) return status;

  const auto t0 = std::chrono::steady_clock::now();
  og::PathGeometric path(*geo);
  bool changed = false;
  if (options_.simplify) {
    og::PathSimplifier simplifier(si_, pdef_->getGoal());
    simplifier.simplifyMax(path);
    changed = true;
  }
  int fallbacks = 0;  // input stretches spliced in unsmoothed (not reported)
  double margin = 0.0;
  if (options_.bspline) {
    BSplineSmootherOptions o = smoother_;
    o.endTurnThreshold = endTurnThreshold();
    changed = bsplineSmooth(si_, o, path, fallbacks, margin) || changed;
  }
  // Keep the post-processed path only if every motion is still valid and it still ends in the
  // goal region as well as the original did.
  bool ok = changed && path.check();
  double diff = pdef_->getSolutionDifference();
  if (ok) {
    double d = 0.0;
    const bool inGoal = pdef_->getGoal()->isSatisfied(path.getStates().back(), &d);
    ok = status == ob::PlannerStatus::EXACT_SOLUTION ? inGoal : d <= diff + 1e-9;
    if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION) diff = d;
  }
  lastPostTime_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!ok) return status;
  lastApplied_ = true;
  lastMargin_ = margin;
  const bool approximate = status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
  pdef_->clearSolutionPaths();
  ob::PlannerSolution sol(std::make_shared<og::PathGeometric>(path));
  sol.setPlannerName(getName());
  if (approximate) sol.setApproximate(diff);
  pdef_->addSolutionPath(sol);
  return status;
}

}  // namespace wmrnav
