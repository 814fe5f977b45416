// wmrnav plan SCENE: plans start -> goal with wmrnav::AStar (OMPL planner, fast footprint path)
// and reports status, time, length, expansions; optional JSON and PNG.
#include <ompl/util/Console.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "Command.h"
#include "SceneOptions.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/planning/AStar.h"
#include "wmrnav/render/SceneRenderer.h"

namespace ob = ompl::base;

namespace wmrnav::cli {
namespace {

struct PlanOptions {
  SceneOptions scene;
  std::string planner = "astar", json, png, heuristic = "octile";
  double time = 10.0, resolution = 0.0, weight = 1.0;
  int connectivity = 8;
};

int runPlan(const PlanOptions& o) {
  if (o.planner != "astar") throw InvalidArgument("--planner: only 'astar' is available here");
  auto scene = std::make_shared<const Scene>(o.scene.load());
  if (!scene->start || !scene->goal)
    throw InvalidArgument(o.scene.scenePath +
                          ": the scene needs a start and a goal (or --start/--goal)");
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto ss = makeSimpleSetup(scene);
  auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
  astar->setResolution(o.resolution);
  astar->setConnectivity(o.connectivity);
  astar->setHeuristic(o.heuristic);
  astar->setWeight(o.weight);
  ss->setPlanner(astar);
  const auto t0 = std::chrono::steady_clock::now();
  ss->setup();
  const double setupTime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto t1 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = ss->solve(o.time);
  const double solveTime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const bool solved = ss->haveSolutionPath();
  std::vector<Pose2> poses;
  if (solved)
    for (const ob::State* s : ss->getSolutionPath().getStates())
      poses.push_back(stateToPose(*ss->getStateSpace(), s));
  std::printf("status: %s\nplanner: wmrnav::AStar (%s path, lattice %d x %d at %g m)\n",
              status.asString().c_str(), astar->usesFastPath() ? "fast" : "generic",
              astar->lattice().width, astar->lattice().height, astar->lattice().resolution);
  std::printf("setup: %.4f s\ntime: %.4f s\nlength: %.4f m\nexpansions: %llu\nstates: %zu\n",
              setupTime, solveTime, solved ? astar->lastPathLength() : 0.0,
              static_cast<unsigned long long>(astar->expansions()), poses.size());
  if (!o.json.empty()) {
    std::ofstream f(o.json);
    if (!f) throw Error("cannot write " + o.json);
    f.precision(10);
    f << "{\"status\":\"" << status.asString()
      << "\",\"planner\":\"wmrnav::AStar\",\"time_s\":" << solveTime
      << ",\"length\":" << (solved ? astar->lastPathLength() : 0.0)
      << ",\"expansions\":" << astar->expansions() << ",\"path\":[";
    for (std::size_t i = 0; i < poses.size(); ++i)
      f << (i ? "," : "") << "[" << poses[i].x << "," << poses[i].y << "," << poses[i].yaw << "]";
    f << "]}\n";
    if (!f) throw Error("cannot write " + o.json);
  }
  if (!o.png.empty()) {
    SceneRenderer r(*scene);
    if (solved) r.drawPath(poses, palette::kPath, 2.0);
    r.drawStartGoal();
    r.writePng(o.png);
  }
  return status == ob::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}

}  // namespace
}  // namespace wmrnav::cli

WMRNAV_COMMAND("plan", "Plan from the scene's start to its goal with wmrnav::AStar",
               [](CLI::App& sub) -> std::function<int()> {
                 auto o = std::make_shared<wmrnav::cli::PlanOptions>();
                 o->scene.add(sub);
                 sub.add_option("--planner", o->planner, "planner (astar)");
                 sub.add_option("--time", o->time, "time limit [s] (default 10)");
                 sub.add_option("--json", o->json, "write status, length and path as JSON");
                 sub.add_option("--png", o->png, "draw the scene and the path into a PNG");
                 sub.add_option("--lattice-resolution", o->resolution,
                                "lattice cell [m]; 0 = automatic (grid resolution or 0.05)");
                 sub.add_option("--connectivity", o->connectivity, "4 or 8 (default 8)");
                 sub.add_option("--heuristic", o->heuristic, "octile, euclidean, manhattan, zero");
                 sub.add_option("--weight", o->weight, "weighted A* (>= 1)");
                 return [o] { return wmrnav::cli::runPlan(*o); };
               });
