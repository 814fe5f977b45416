// wmrnav plan SCENE: plans start -> goal with wmrnav::AStar (or any registered OMPL planner) on
// the real footprint, optionally smooths with the verified B-spline, and reports status, time,
// length, expansions and the path metrics; optional JSON and PNG (the Pipeline's report).

#include <cstdio>

#include "Command.h"
#include "Report.h"
#include "SceneOptions.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/Pipeline.h"

namespace wmrnav::cli {
namespace {

struct PlanOptions {
  SceneOptions scene;
  std::string planner = "astar", json, png, heuristic = "octile", smooth = "none", lattice = "auto";
  double time = 10.0, resolution = 0.0, weight = 1.0, margin = 0.0;
  int connectivity = 8, order = 3, headings = 0;
};

int runPlan(const PlanOptions& o) {
  auto scene = std::make_shared<const Scene>(o.scene.load());
  if (!scene->start || !scene->goal)
    throw InvalidArgument(o.scene.scenePath +
                          ": the scene needs a start and a goal (or --start/--goal)");
  PipelineOptions po;
  po.planner = o.planner;
  po.planningTime = o.time;
  if (o.planner == "astar" || o.planner == "wmrnav::AStar") {
    po.plannerParams = {{"resolution", std::to_string(o.resolution)},
                        {"connectivity", std::to_string(o.connectivity)},
                        {"heuristic", o.heuristic},
                        {"weight", std::to_string(o.weight)},
                        {"lattice", o.lattice},
                        {"headings", std::to_string(o.headings)}};
  }
  po.safetyMargin = o.margin;
  po.smooth = o.smooth == "bspline";
  po.smoother.order = o.order;
  po.track = false;
  po.recordExpanded = !o.png.empty();
  const PipelineResult r = runPipeline(scene, po);
  printPipelineSummary(*scene, r);
  if (!r.plannerChoices.empty()) std::printf("lattice     %s\n", r.plannerChoices.c_str());
  if (r.safetyMargin > 0.0 || o.margin > 0.0)
    std::printf("margin      planned with a %.3f m safety margin (%d attempt%s)\n", r.safetyMargin,
                r.planningAttempts, r.planningAttempts == 1 ? "" : "s");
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

}  // namespace
}  // namespace wmrnav::cli

WMRNAV_COMMAND("plan", "Plan from the scene's start to its goal (A* by default), optionally smooth",
               [](CLI::App& sub) -> std::function<int()> {
                 using namespace wmrnav::cli;
                 auto o = std::make_shared<PlanOptions>();
                 o->scene.add(sub);
                 sub.add_option("--planner", o->planner,
                                "astar, or a registered OMPL planner (e.g. geometric::RRTConnect)")
                     ->capture_default_str();
                 sub.add_option("--time", o->time, "time limit [s]")
                     ->check(positiveNumber())
                     ->capture_default_str();
                 sub.add_option("--smooth", o->smooth, "none or bspline")
                     ->check(CLI::IsMember({"none", "bspline"}))
                     ->capture_default_str();
                 sub.add_option("--order", o->order, "B-spline order k (3: the paper; 4: C2)")
                     ->check(CLI::Range(3, 8))
                     ->capture_default_str();
                 sub.add_option("--margin", o->margin,
                                "plan with the footprint grown by this safety margin [m]")
                     ->check(CLI::NonNegativeNumber)
                     ->capture_default_str();
                 sub.add_option(
                     "--json", o->json,
                     "write status, paths (raw_path, smoothed_path), metrics, footprint");
                 sub.add_option("--png", o->png, "draw scene, expanded cells and paths into a PNG");
                 sub.add_option(
                        "--lattice-resolution", o->resolution,
                        "lattice cell [m]; 0 = automatic (follows the extent, footprint and map)")
                     ->check(CLI::NonNegativeNumber);
                 sub.add_option("--connectivity", o->connectivity, "4 or 8")
                     ->check(CLI::IsMember({4, 8}))
                     ->capture_default_str();
                 sub.add_option("--heuristic", o->heuristic, "octile, euclidean, manhattan, zero")
                     ->check(CLI::IsMember({"octile", "euclidean", "manhattan", "zero"}))
                     ->capture_default_str();
                 sub.add_option("--weight", o->weight, "weighted A* (>= 1)")
                     ->check(CLI::Range(1.0, 100.0))
                     ->capture_default_str();
                 sub.add_option("--lattice", o->lattice,
                                "auto (heading unless the footprint is close to a disc), cell "
                                "(turns on the spot at cells) or heading ((cell, heading) "
                                "lattice with reversing: cars in parking bays)")
                     ->check(CLI::IsMember({"auto", "cell", "heading"}))
                     ->capture_default_str();
                 sub.add_option("--headings", o->headings,
                                "headings of the heading lattice; 0 = automatic (32 for elongated "
                                "footprints, else 16)")
                     ->check(CLI::IsMember({0, 8, 16, 32}))
                     ->capture_default_str();
                 return [o] { return runPlan(*o); };
               });
