// The paper's whole chain as one call: plan (A* by default, or any registered OMPL planner) →
// B-spline smoothing verified with the footprint → closed-loop tracking with a controller.
// The CLI's plan / track / demo subcommands and the examples are thin layers over this.
#pragma once

#include <ompl/base/PlannerStatus.h>

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/control/Gains.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/metrics/PathMetrics.h"
#include "wmrnav/smoothing/BSplineSmoother.h"

namespace wmrnav {

struct PipelineOptions {
  /// "astar" (wmrnav::AStar, built in) or any PlannerRegistry name ("geometric::RRTConnect", ...).
  std::string planner = "astar";
  /// Planner parameters (ParamSet names, e.g. {"resolution", "0.1"}).
  std::map<std::string, std::string> plannerParams;
  /// [s] termination condition for planning as a whole: the margin attempts share it (each
  /// attempt gets what the earlier ones left), so planning never takes longer than this.
  double planningTime = 10.0;
  /// Plan and smooth with the footprint grown by this margin [m] (Polygon::buffered), so the
  /// path keeps room for tracking error; tracking is checked against the real footprint.
  /// Shortest paths otherwise graze obstacles, which no real tracker follows without touching.
  double safetyMargin = 0.15;
  /// When no path exists with the margin, retry with half of it, down to zero (a narrow passage
  /// may only be passable without margin), within planningTime. The margin used and every
  /// attempt are reported (PipelineResult::marginAttempts); callers print a fall-back.
  bool relaxMargin = true;
  bool smooth = true;
  /// Shortcutting on by default: A*'s lattice path has staircase vertices that would become
  /// control points and put tight, useless wiggles into the spline.
  BSplineSmootherOptions smoother = [] {
    BSplineSmootherOptions o;
    o.shortcut = true;
    return o;
  }();
  bool track = true;
  /// "fuzzy", "fuzzy_ff", "pure_pursuit" or "kanayama".
  std::string controller = "fuzzy";
  std::optional<Gains> gains;  ///< fuzzy scaling factors (overrides controllerParams' gains)
  /// Controller parameter file (ControllerFactory.h); empty: the shipped config/gains default.
  std::string controllerParams;
  SimOptions sim;
  /// Keep A*'s expanded cell centres for pictures.
  bool recordExpanded = false;
};

/// One planning attempt with a given safety margin.
struct MarginAttempt {
  double margin = 0.0;  ///< [m]
  ompl::base::PlannerStatus status;
  double timeSeconds = 0.0;  ///< planning time of this attempt
};

struct PipelineResult {
  ompl::base::PlannerStatus status;
  std::string plannerName;
  double safetyMargin = 0.0;  ///< the margin the path was planned with [m]
  /// The margin the smoothed path was verified with [m]; may exceed safetyMargin when the
  /// planner had to relax it (the spline needs less room than lattice rotations in place).
  double smoothingMargin = 0.0;
  /// The curvature limit [1/m] the smoothed path was judged against
  /// (SmoothingResult::curvatureLimitExceeded): options.smoother.curvatureLimit if finite, else
  /// min(robot.maxCurvature, robot.curvatureAt(tracking speed)) (tracking speed only when
  /// tracking); +infinity when none applies.
  double curvatureLimit = std::numeric_limits<double>::infinity();
  /// The planner's ParamSet as it ran (values it adjusted included), for the report.
  std::map<std::string, std::string> plannerParams;
  double marginAsked = 0.0;  ///< the margin asked for [m] (0 for a point robot)
  std::vector<MarginAttempt> marginAttempts;
  /// True when the path was planned with less margin than asked (a fall-back).
  bool marginRelaxed() const { return safetyMargin < marginAsked; }
  int planningAttempts = 0;
  double planningTimeSeconds = 0.0;  ///< the whole planning time [s, wall]: setup() + solve()
  /// Why planning failed, one line ("" when solved); A*: AStar::lastFailure().
  std::string failure;
  /// A*: the lattice, headings and resolution it chose (AStar::automaticChoices()).
  std::string plannerChoices;
  std::uint64_t expansions = 0;    ///< A* only
  double latticeResolution = 0.0;  ///< A* only: the lattice cell it searched [m] (exact)
  std::vector<Pose2> rawPath;      ///< the planner's path (A*: lattice vertices, rotations)
  PathMetrics rawMetrics;
  std::optional<SmoothingResult> smoothing;
  PathMetrics smoothedMetrics;
  std::optional<SimResult> tracking;
  std::string controllerName;
  std::vector<Eigen::Vector2d> expandedCells;  ///< A* expanded cell centres (if recorded)
  double expandedCellSize = 0.0;               ///< lattice spacing [m]
  /// The path the controller tracked (smoothed if smoothing ran and was valid, else raw).
  const std::vector<Pose2>& trackedPath() const {
    return smoothing && smoothing->valid ? smoothing->path : rawPath;
  }
  bool solved() const { return status == ompl::base::PlannerStatus::EXACT_SOLUTION; }
};

/// The reference a tracker follows along a planned path: distinct consecutive positions (the
/// planner's rotations in place dropped — trackers turn where the path turns), the last pose
/// carrying the goal yaw.
std::vector<Pose2> trackingReference(const std::vector<Pose2>& path, const Pose2& goal);

/// Runs the chain on the scene's start and goal. Planner failures are reported in `status`
/// (smoothing and tracking are then skipped); bad options throw InvalidArgument.
PipelineResult runPipeline(std::shared_ptr<const Scene> scene, const PipelineOptions& options,
                           std::shared_ptr<const CollisionWorld> world = nullptr);

}  // namespace wmrnav
