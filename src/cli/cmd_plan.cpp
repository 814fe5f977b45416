// wmrnav plan SCENE: plans start -> goal with wmrnav::AStar (or any registered OMPL planner) on
// the real footprint, optionally smooths with the verified B-spline, and reports status, time,
// length, expansions and the path metrics; optional JSON and PNG (the Pipeline's report).

#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <iostream>

#include "Command.h"
#include "Report.h"
#include "SceneOptions.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/Limits.h"
#include "wmrnav/pipeline/Pipeline.h"

namespace wmrnav::cli {
namespace {

struct PlanOptions {
  SceneOptions scene;
  std::string planner = "astar", json, png, heuristic = "octile", smooth = "none", lattice = "auto",
              anyAngle = "on";
  double time = 10.0, resolution = 0.0, weight = 1.0, margin = 0.0;
  int connectivity = 8, order = 3, headings = 0;
  double keepClearance = BSplineSmootherOptions{}.keepClearance;
  std::optional<std::uint32_t> seed;
  std::optional<double> clearanceWeight;
  std::vector<std::string> params;
  // The A*-only options, to warn when they were given with another planner.
  std::vector<CLI::Option*> astarOnly;
};

bool isAStar(const std::string& p) { return p == "astar" || p == "wmrnav::AStar"; }

// %.17g: the value round-trips (std::to_string printed 6 decimals: 4e-7 became "0.000000",
// the automatic resolution).
std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

int runPlan(const PlanOptions& o) {
  for (const auto& out : {std::pair{"--json", o.json}, std::pair{"--png", o.png}})
    checkOutputPath(out.first, out.second, o.scene.inputFiles());
  if (!o.json.empty() && !o.png.empty() && o.json == o.png)
    throw InvalidArgument("--json and --png name the same file '" + o.json + "'");
  if (o.seed) ompl::RNG::setSeed(*o.seed);
  auto scene = std::make_shared<const Scene>(o.scene.load());
  if (!scene->start || !scene->goal)
    throw InvalidArgument(o.scene.scenePath +
                          ": the scene needs a start and a goal (or --start/--goal)");
  auto world = std::make_shared<const CollisionWorld>(*scene);
  checkStartGoal(*scene, *world);
  PipelineOptions po;
  po.planner = o.planner;
  po.planningTime = o.time;
  if (isAStar(o.planner)) {
    po.plannerParams = {{"resolution", exact(o.resolution)},
                        {"connectivity", std::to_string(o.connectivity)},
                        {"heuristic", o.heuristic},
                        {"weight", exact(o.weight)},
                        {"lattice", o.lattice},
                        {"headings", std::to_string(o.headings)},
                        {"any_angle", o.anyAngle == "on" ? "1" : "0"}};
    if (o.clearanceWeight) po.plannerParams["clearance_weight"] = exact(*o.clearanceWeight);
  } else {
    for (const CLI::Option* opt : o.astarOnly)
      if (opt->count() > 0)
        std::cerr << "wmrnav: warning: " << opt->get_name() << " applies to wmrnav::AStar only; "
                  << "ignored with " << o.planner << " (use --param for its parameters)\n";
  }
  for (const auto& p : o.params) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InvalidArgument("--param: expected NAME=VALUE, got '" + p + "'");
    po.plannerParams[p.substr(0, eq)] = p.substr(eq + 1);
  }
  po.safetyMargin = o.margin;
  po.smooth = o.smooth == "bspline";
  po.smoother.order = o.order;
  po.smoother.keepClearance = o.keepClearance;
  po.track = false;
  po.recordExpanded = !o.png.empty();
  const PipelineResult r = runPipeline(scene, po, world);
  printPipelineSummary(*scene, r);
  if (o.seed) std::printf("seed        %u (OMPL's RNG)\n", static_cast<unsigned>(*o.seed));
  if (!r.plannerChoices.empty()) std::printf("lattice     %s\n", r.plannerChoices.c_str());
  if (!o.json.empty()) writePipelineJson(o.json, *scene, r);
  if (!o.png.empty()) renderPipeline(o.png, *scene, r);
  if (r.solved()) return 0;
  // One line, and the exit code: 2 for bad input (invalid start / goal), 1 for no path.
  std::fprintf(stderr, "error: %s\n", r.failure.c_str());
  const auto st = ompl::base::PlannerStatus::StatusType(r.status);
  return st == ompl::base::PlannerStatus::INVALID_START ||
                 st == ompl::base::PlannerStatus::INVALID_GOAL
             ? 2
             : 1;
}

std::function<int()> setupPlan(CLI::App& sub) {
  auto o = std::make_shared<PlanOptions>();
  o->scene.add(sub);
  sub.add_option("--planner", o->planner,
                 "astar, or a registered OMPL planner (e.g. geometric::RRTConnect)")
      ->capture_default_str();
  sub.add_option("--time", o->time,
                 "time limit [s] for planning as a whole (margin attempts share it)")
      ->check(numberIn(1e-6, limits::kMaxTimeLimit, "s"))
      ->capture_default_str();
  sub.add_option("--seed", o->seed, "seed OMPL's random number generator (sampling planners)")
      ->check(integerIn(1, 4294967295LL));
  sub.add_option("--param", o->params,
                 "NAME=VALUE: set a parameter of the chosen planner (OMPL "
                 "ParamSet, e.g. range=0.5); repeatable; unknown names are listed")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub.add_option("--smooth", o->smooth, "none or bspline")
      ->check(CLI::IsMember({"none", "bspline"}))
      ->capture_default_str();
  sub.add_option("--order", o->order, "B-spline order k (3: the paper; 4: C2)")
      ->check(CLI::Range(3, 8))
      ->capture_default_str();
  sub.add_option("--keep-clearance", o->keepClearance,
                 "with --smooth bspline: keep this fraction of the raw path's clearance "
                 "(capped at 0.3 m); 0 = off (the curve may graze obstacles)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  sub.add_option("--margin", o->margin,
                 "plan with the footprint grown by this safety margin [m]; when no "
                 "path exists with it, smaller margins are tried within --time "
                 "(printed)")
      ->check(numberIn(0.0, limits::kMaxMargin, "m"))
      ->capture_default_str();
  sub.add_option("--json", o->json,
                 "write status, paths (raw_path, smoothed_path), metrics, footprint");
  sub.add_option("--png", o->png, "draw scene, expanded cells and paths into a PNG");
  auto* res = sub.add_option("--lattice-resolution", o->resolution,
                             "lattice cell [m]: 0 = automatic (follows the extent, "
                             "footprint and map), else 1e-4 .. 1e3")
                  ->check(CLI::Validator(
                      [](std::string& s) -> std::string {
                        std::string t = s;
                        if (numberIn(0, 0)(t).empty()) return "";
                        t = s;
                        return numberIn(1e-4, 1e3, "m (or 0 = automatic)")(t);
                      },
                      "0 or [1e-4, 1e3]"));
  auto* conn = sub.add_option("--connectivity", o->connectivity, "4 or 8")
                   ->check(CLI::IsMember({4, 8}))
                   ->capture_default_str();
  auto* heur = sub.add_option("--heuristic", o->heuristic, "octile, euclidean, manhattan, zero")
                   ->check(CLI::IsMember({"octile", "euclidean", "manhattan", "zero"}))
                   ->capture_default_str();
  auto* weight = sub.add_option("--weight", o->weight, "weighted A* (>= 1)")
                     ->check(numberIn(1.0, 100.0))
                     ->capture_default_str();
  auto* lat = sub.add_option("--lattice", o->lattice,
                             "auto (heading unless the footprint is close to a disc), cell "
                             "(turns on the spot at cells) or heading ((cell, heading) "
                             "lattice with reversing: cars in parking bays)")
                  ->check(CLI::IsMember({"auto", "cell", "heading"}))
                  ->capture_default_str();
  auto* hd = sub.add_option("--headings", o->headings,
                            "headings of the heading lattice; 0 = automatic (32 for elongated "
                            "footprints, else 16)")
                 ->check(CLI::IsMember({0, 8, 16, 32}))
                 ->capture_default_str();
  auto* cw = sub.add_option("--clearance-weight", o->clearanceWeight,
                            "A* clearance cost: extra travel cost near obstacles (0 = shortest "
                            "paths; default: the planner's clearance_weight, docs/clearance.md)")
                 ->check(numberIn(0.0, 100.0));
  auto* any = sub.add_option("--any-angle", o->anyAngle,
                             "any-angle shortcuts on the cell lattice (Lazy Theta*, exact "
                             "footprint line of sight); ignored on the heading lattice")
                  ->check(CLI::IsMember({"on", "off"}))
                  ->capture_default_str();
  o->astarOnly = {res, conn, heur, weight, lat, hd, cw, any};
  return [o] { return runPlan(*o); };
}

}  // namespace
}  // namespace wmrnav::cli

WMRNAV_COMMAND("plan", "Plan from the scene's start to its goal (A* by default), optionally smooth",
               wmrnav::cli::setupPlan);
