// wmrnav::AStar as an OMPL planner on the shipped scenes (maps/*.yaml): the fast path (wmrnav's
// FootprintValidityChecker, ConfigurationGrid built in setup) against the generic path (the same
// CollisionWorld check behind a plain lambda, so si->isValid / si->checkMotion per lattice edge).
// "cold": each iteration builds a fresh planner (setup + solve). "warm": clear() + solve() on one
// planner (clear() forgets the validity caches and the configuration space too, issue 11, so the
// two differ only by the planner's construction and setup()).
// Counter "expansions" per solve; compare the two rows of a scene for the generic/fast ratio.
//
// overrun/<map>: solve(t) with a time limit t far below the work the query needs, on the 2048^2
// empty test map (Dijkstra, 0.5 x 0.4 m robot) and the ROS warehouse (defaults, 0.30 m robot):
// counters limit_ms, and overrun_mean_ms / overrun_max_ms = wall time of SimpleSetup::solve(t)
// minus t (issue 11: t + 5 ms at most); cpu_mean_ms / cpu_max_ms = the planning thread's CPU time
// per solve (wall time on a loaded machine includes preemption).
#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>

#include "BenchData.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
using namespace wmrnav;

namespace {

void BM_Scene(benchmark::State& state, std::string file, bool fast, bool cold) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto path = bench::projectMap(file.c_str());
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("scene missing");
    return;
  }
  auto scene = std::make_shared<const Scene>(loadScene(path.string()));
  auto world = std::make_shared<const CollisionWorld>(*scene);
  auto ss = makeSimpleSetup(scene, {}, world);
  if (!fast) {
    auto space = ss->getStateSpace();
    ss->setStateValidityChecker(
        [world, space](const ob::State* s) { return world->isValid(stateToPose(*space, s)); });
  }
  auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
  ss->setPlanner(astar);
  const auto t0 = std::chrono::steady_clock::now();
  ss->setup();
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto _ : state) {
    if (cold) {  // a fresh planner: setup (configuration grid / empty caches) + solve
      astar = std::make_shared<AStar>(ss->getSpaceInformation());
      ss->setPlanner(astar);
      ss->setup();
    }
    ss->clear();
    const auto status = ss->solve(60.0);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) state.SkipWithError("not solved");
  }
  state.counters["setup_s"] = setup;
  state.counters["expansions"] = static_cast<double>(astar->expansions());
  state.counters["length_m"] = astar->lastPathLength();
  state.counters["fast"] = astar->usesFastPath();
}

void BM_Overrun(benchmark::State& state, std::string map, double limit) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  std::shared_ptr<Scene> scene;
  if (map == "grid2048") {
    scene = std::make_shared<Scene>();
    scene->grid = OccupancyGrid(2048, 2048, 0.05);
    scene->bounds = scene->grid->bounds();
    scene->robot.footprint = Polygon::rectangle(0.5, 0.4);
    scene->start = Pose2(1.0, 1.0, 0.0);
    scene->goal = Pose2(101.0, 101.0, 0.0);
  } else {
    const auto path = bench::dataDir() / "ros/warehouse.yaml";
    if (!std::filesystem::exists(path)) {
      state.SkipWithError("ROS warehouse map missing");
      return;
    }
    scene = std::make_shared<Scene>(loadScene(path.string()));
    scene->robot.footprint = Polygon::rectangle(0.30, 0.30);
    scene->start = Pose2(-12.0, -20.0, 1.5708);  // exp3_ros.yaml, query 0
    scene->goal = Pose2(12.0, 15.0, 0.0);
  }
  auto ss = makeSimpleSetup(std::shared_ptr<const Scene>(scene));
  auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
  if (map == "grid2048") astar->setHeuristic("zero");
  ss->setPlanner(astar);
  ss->setup();
  double sum = 0.0, worst = 0.0, cpuSum = 0.0, cpuWorst = 0.0;
  auto cpuNow = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  };
  for (auto _ : state) {
    ss->clear();
    const double c0 = cpuNow();
    const auto t0 = std::chrono::steady_clock::now();
    const auto status = ss->solve(limit);
    const double over =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - limit;
    const double cpu = cpuNow() - c0;
    cpuSum += cpu;
    cpuWorst = std::max(cpuWorst, cpu);
    if (status != ob::PlannerStatus::TIMEOUT) state.SkipWithError("did not time out");
    sum += over;
    worst = std::max(worst, over);
  }
  state.counters["limit_ms"] = 1e3 * limit;
  state.counters["overrun_mean_ms"] = 1e3 * sum / static_cast<double>(state.iterations());
  state.counters["overrun_max_ms"] = 1e3 * worst;
  // The planning thread's CPU time per solve (what the planner itself spent, without preemption).
  state.counters["cpu_mean_ms"] = 1e3 * cpuSum / static_cast<double>(state.iterations());
  state.counters["cpu_max_ms"] = 1e3 * cpuWorst;
}

}  // namespace

int main(int argc, char** argv) {
  for (const char* f : {"default.yaml", "office.yaml", "narrow_passage.yaml"}) {
    const std::string n(f);
    for (bool cold : {true, false}) {
      const std::string tag = cold ? "cold/" : "warm/";
      benchmark::RegisterBenchmark(("fast/" + tag + n).c_str(), BM_Scene, n, true, cold)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("generic/" + tag + n).c_str(), BM_Scene, n, false, cold)
          ->Unit(benchmark::kMillisecond);
    }
  }
  for (const char* m : {"grid2048", "ros_warehouse"})
    for (double t : {0.001, 0.01})
      benchmark::RegisterBenchmark(
          ("overrun/" + std::string(m) + "/" + std::to_string(int(t * 1e3)) + "ms").c_str(),
          BM_Overrun, std::string(m), t)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime()
          ->Iterations(20);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
