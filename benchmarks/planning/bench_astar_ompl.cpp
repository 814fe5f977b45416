// wmrnav::AStar as an OMPL planner on the shipped scenes (maps/*.yaml): the fast path (wmrnav's
// FootprintValidityChecker, ConfigurationGrid built in setup) against the generic path (the same
// CollisionWorld check behind a plain lambda, so si->isValid / si->checkMotion per lattice edge).
// "cold": each iteration builds a fresh planner (setup + solve: the fast path's configuration
// grid, the generic path's empty validity caches). "warm": clear() + solve() on one planner,
// whose validity caches survive clear() (they depend on the map, not the query).
// Counter "expansions" per solve; compare the two rows of a scene for the generic/fast ratio.
#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <filesystem>

#include "BenchData.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/AStar.h"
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
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
