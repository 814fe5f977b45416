#include "wmrnav/pipeline/Pipeline.h"

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "wmrnav/control/ControllerRegistry.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Limits.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/AStarDefaults.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/PlannerRegistry.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/SmoothedPlanner.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace wmrnav {

std::vector<Pose2> trackingReference(const std::vector<Pose2>& path, const Pose2& goal) {
  std::vector<Pose2> ref;
  for (const auto& p : path)
    if (ref.empty() || (p.position() - ref.back().position()).norm() > 1e-9) ref.push_back(p);
  if (!ref.empty()) ref.back().yaw = goal.yaw;
  return ref;
}

PipelineResult runPipeline(std::shared_ptr<const Scene> scene, const PipelineOptions& options,
                           std::shared_ptr<const CollisionWorld> world) {
  if (!scene) throw InvalidArgument("runPipeline: null scene");
  if (!scene->start || !scene->goal)
    throw InvalidArgument("scene '" + scene->name + "' has no start or goal (give --start/--goal)");
  if (!(options.planningTime > 0.0 && options.planningTime <= limits::kMaxTimeLimit))
    throw InvalidArgument("planning time must be in (0, 1e6] s, got " +
                          std::to_string(options.planningTime));
  if (!(options.safetyMargin >= 0.0 && options.safetyMargin <= limits::kMaxMargin))
    throw InvalidArgument("safety margin must be a finite number in [0, 1000] m, got " +
                          std::to_string(options.safetyMargin));
  if (!world) world = std::make_shared<const CollisionWorld>(*scene);

  PipelineResult r;
  std::shared_ptr<const CollisionWorld> planWorld = world;
  std::shared_ptr<ompl::geometric::SimpleSetup> ss;
  double margin = scene->robot.isPoint() ? 0.0 : options.safetyMargin;
  r.marginAsked = margin;
  // The attempts share the time limit: each gets what is left of it.
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.planningTime));
  while (true) {
    const double remaining = std::chrono::duration<double>(deadline - Clock::now()).count();
    if (r.planningAttempts > 0 && remaining <= 1e-3) break;  // keep the last attempt's status
    std::shared_ptr<const Scene> planScene = scene;
    planWorld = world;
    if (margin > 0.0) {
      auto inflated = std::make_shared<Scene>(*scene);
      inflated->robot.footprint = scene->robot.footprint.buffered(margin);
      planScene = inflated;
      planWorld = std::make_shared<const CollisionWorld>(*inflated);
    }
    SimpleSetupOptions so;
    so.realVector = scene->robot.isPoint() && options.planner == "astar";
    ss = makeSimpleSetup(planScene, so, planWorld);
    const auto& si = ss->getSpaceInformation();
    const std::string plannerName = options.planner == "astar" ? "wmrnav::AStar" : options.planner;
    // A*'s clearance cost and floor exist to keep at least half of the best achievable
    // clearance (the widest corridor's, capped at kClearanceCap). A margin of at least half the
    // cap already guarantees that for the real footprint (every pose keeps the margin), so with
    // such a margin the cost is switched off, and said so, unless the caller set it: on the grown
    // footprint's coarse lattice the floor's estimate forbade corridors the margin leaves
    // drivable (a 40.7 m detour instead of 15.5 m on ROS depot #2), and the cost shaped heading-
    // lattice paths into parking bays that the fuzzy tracker could not dock (Bench-MR parking3 #2).
    std::map<std::string, std::string> params = options.plannerParams;
    std::string marginNote;
    if (options.planner == "astar" && margin >= 0.5 * astar_defaults::kClearanceCap &&
        !params.count("clearance_weight") && !params.count("clearance_floor")) {
      params["clearance_weight"] = "0";
      params["clearance_floor"] = "0";
      char b[200];
      std::snprintf(b, sizeof b,
                    "; clearance cost off: the %.3g m margin already keeps half of the %.3g m "
                    "clearance cap (set clearance_weight to use both)",
                    margin, astar_defaults::kClearanceCap);
      marginNote = b;
    }
    const ob::PlannerPtr planner = PlannerRegistry::instance().create(plannerName, si, params);
    ss->setPlanner(planner);
    r.plannerName = planner->getName();
    r.safetyMargin = margin;
    ++r.planningAttempts;
    // The whole planning time, setup() included (issue 11); the attempts share the time limit.
    const auto t0 = std::chrono::steady_clock::now();
    r.status = ss->solve(std::max(remaining, 1e-3));
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.planningTimeSeconds += took;
    r.marginAttempts.push_back({margin, r.status, took});
    r.failure = r.solved() ? "" : r.status.asString();
    r.plannerParams.clear();
    planner->params().getParams(r.plannerParams);
    if (auto* astar = dynamic_cast<AStar*>(planner.get())) {
      if (!r.solved() && !astar->lastFailure().empty()) r.failure = astar->lastFailure();
      r.plannerChoices = astar->automaticChoices() + marginNote;
      r.expansions += astar->expansions();
      r.latticeResolution = astar->getResolution();
      if (options.recordExpanded) {
        ob::PlannerData data(si);
        astar->getPlannerData(data);
        r.expandedCells.clear();
        r.expandedCells.reserve(data.numVertices());
        for (unsigned int i = 0; i < data.numVertices(); ++i) {
          const Pose2 p = stateToPose(*si->getStateSpace(), data.getVertex(i).getState());
          r.expandedCells.emplace_back(p.x, p.y);
        }
        r.expandedCellSize = astar->getResolution();
      }
    }
    // Start/goal invalid with the margin, or no path with it: relax. Invalid start/goal with
    // the real footprint (margin 0) is final.
    if (r.solved() || !options.relaxMargin || margin == 0.0) break;
    margin = margin > 0.02 ? 0.5 * margin : 0.0;
  }
  if (!r.solved()) return r;

  r.rawPath = pathToPoses(ss->getSolutionPath());
  r.rawMetrics = computePathMetrics(r.rawPath, world.get());
  std::vector<Pose2> toTrack = r.rawPath;
  std::unique_ptr<Controller> controller;
  if (options.track) {
    if (options.controller == "fuzzy" && options.gains) {
      controller = std::make_unique<FuzzyController>(scene->robot, FuzzyController::defaultEngine(),
                                                     *options.gains);
    } else {
      if (options.gains) throw InvalidArgument("--gains applies to the fuzzy controller only");
      controller = ControllerRegistry::instance().create(options.controller, scene->robot,
                                                         options.controllerParams);
    }
  }
  // Curvature limit from the robot unless the caller set one: its own turning limit, and the
  // curvature its wheels can follow at the tracking speed without slowing down (eq. 21).
  r.curvatureLimit = options.smoother.curvatureLimit;
  if (!std::isfinite(r.curvatureLimit)) {
    r.curvatureLimit = scene->robot.maxCurvature;
    if (controller)
      r.curvatureLimit =
          std::min(r.curvatureLimit, scene->robot.curvatureAt(controller->nominalSpeed()));
  }
  if (options.smooth) {
    BSplineSmootherOptions so = options.smoother;
    so.curvatureLimit = r.curvatureLimit > 0.0 ? r.curvatureLimit : 1e-12;
    BSplineSmoother smoother(so);
    // When the planner needed a smaller margin than asked (a lattice rotation in place that only
    // fits without it), the spline, which has no rotations in place, often still fits with one:
    // try the asked margins first. Otherwise a margin-0 spline grazes obstacles (parking1: 1 mm)
    // and any tracking error collides.
    const double asked = scene->robot.isPoint() ? 0.0 : options.safetyMargin;
    for (double m = asked; m > r.safetyMargin && m >= 0.01; m *= 0.5) {
      auto inflated = std::make_shared<Scene>(*scene);
      inflated->robot.footprint = scene->robot.footprint.buffered(m);
      SmoothingResult s = smoother.smooth(r.rawPath, CollisionWorld(*inflated));
      if (s.valid) {
        r.smoothing = std::move(s);
        r.smoothingMargin = m;
        break;
      }
    }
    // Else smooth against the same (inflated) world the path was planned in, so its margin holds.
    if (!r.smoothing) {
      r.smoothing = smoother.smooth(r.rawPath, *planWorld);
      r.smoothingMargin = r.safetyMargin;
    }
    r.smoothedMetrics = computePathMetrics(r.smoothing->path, world.get());
    if (r.smoothing->valid) toTrack = r.smoothing->path;
  }
  if (controller) {
    r.controllerName = controller->name();
    const std::vector<Pose2> ref = trackingReference(toTrack, *scene->goal);
    if (ref.size() >= 2) {
      SimOptions sim = options.sim;
      if (!sim.start) sim.start = *scene->start;
      r.tracking = simulateTrace(ReferencePath(ref), *controller, sim, world.get());
    }
  }
  return r;
}

}  // namespace wmrnav
