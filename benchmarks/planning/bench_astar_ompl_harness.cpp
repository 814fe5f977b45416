// OMPL's geometric planner harness environments (tests/ompl/OmplHarnessEnvs.h: the env1 15 x 15
// grid and the 2-D circles queries, plain ob::StateValidityChecker on a 2-D RealVectorStateSpace):
// average solve time of wmrnav::AStar (defaults) against og::RRTConnect (range 10, as OMPL's test)
// in the same process. Cold as OMPL's test: env1 = a fresh planner per iteration (setup + solve);
// circles = one planner, each query after clear() + clearSolutionPaths(), the iteration time
// divided by the query count in the counter "per_query" (CPU seconds). A run that does not solve is
// an error.
#include <benchmark/benchmark.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <string>

#include "OmplHarnessEnvs.h"
#include "wmrnav/ompl/AStar.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace wmrnav::test::harness;

namespace {

// The harness checker, counting its si->isValid calls (the counter "states": the measure of
// validity work that does not depend on who subdivides motions; wmrnav::AStar runs OMPL's
// DiscreteMotionValidator subdivision itself, so its "motions" count only si->checkMotion calls).
template <class Checker>
class Counting : public Checker {
 public:
  using Checker::Checker;
  bool isValid(const ob::State* s) const override {
    ++calls;
    return Checker::isValid(s);
  }
  mutable unsigned long calls = 0;
};

template <class Checker>
std::shared_ptr<Counting<Checker>> countStates(const ob::SpaceInformationPtr& si) {
  auto c = std::make_shared<Counting<Checker>>(si);
  si->setStateValidityChecker(c);
  si->setup();
  return c;
}

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "AStar") return std::make_shared<wmrnav::AStar>(si);
  auto p = std::make_shared<og::RRTConnect>(si);
  p->setRange(10.0);
  return p;
}

void BM_Env1(benchmark::State& state, std::string planner) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto si = env1Space();
  const auto counter = countStates<GridChecker>(si);
  double length = 0.0, expansions = 0.0;
  std::string label;
  const auto mv = si->getMotionValidator();
  const unsigned motions0 = mv->getValidMotionCount() + mv->getInvalidMotionCount();
  for (auto _ : state) {
    const auto pdef = env1Problem(si);
    const auto p = makePlanner(planner, si);
    p->setProblemDefinition(pdef);
    p->setup();
    if (p->solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION) {
      state.SkipWithError("not solved");
      return;
    }
    length += pdef->getSolutionPath()->length();
    if (const auto* a = dynamic_cast<const wmrnav::AStar*>(p.get())) {
      label = a->automaticChoices();
      expansions += static_cast<double>(a->expansions());
    }
  }
  state.SetLabel(label);
  const double it = static_cast<double>(state.iterations());
  state.counters["length"] = length / it;
  state.counters["expansions"] = expansions / it;
  // si->checkMotion calls per solve (the solution's verification included).
  state.counters["motions"] =
      (mv->getValidMotionCount() + mv->getInvalidMotionCount() - motions0) / it;
  state.counters["states"] = static_cast<double>(counter->calls) / it;
}

void BM_Circles(benchmark::State& state, std::string planner) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto si = circlesSpace();
  const auto counter = countStates<CirclesChecker>(si);
  double length = 0.0, expansions = 0.0;
  std::string label;
  const auto mv = si->getMotionValidator();
  const unsigned motions0 = mv->getValidMotionCount() + mv->getInvalidMotionCount();
  for (auto _ : state) {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    setQuery(si, pdef, kQueries[0].sx, kQueries[0].sy, kQueries[0].gx, kQueries[0].gy);
    const auto p = makePlanner(planner, si);
    p->setProblemDefinition(pdef);
    p->setup();
    for (const Query& q : kQueries) {
      setQuery(si, pdef, q.sx, q.sy, q.gx, q.gy);
      p->clear();
      pdef->clearSolutionPaths();
      if (p->solve(5.0) != ob::PlannerStatus::EXACT_SOLUTION) {
        state.SkipWithError("not solved");
        return;
      }
      length += pdef->getSolutionPath()->length();
      if (const auto* a = dynamic_cast<const wmrnav::AStar*>(p.get()))
        expansions += static_cast<double>(a->expansions());
    }
    if (const auto* a = dynamic_cast<const wmrnav::AStar*>(p.get())) label = a->automaticChoices();
  }
  state.SetLabel(label);
  const double n = static_cast<double>(state.iterations() * kQueries.size());
  state.counters["length"] = length / n;
  state.counters["expansions"] = expansions / n;
  state.counters["motions"] =
      (mv->getValidMotionCount() + mv->getInvalidMotionCount() - motions0) / n;
  state.counters["states"] = static_cast<double>(counter->calls) / n;
  // Inverted iteration-invariant rate = CPU time / (iterations x queries): CPU time per query.
  state.counters["per_query"] = benchmark::Counter(
      static_cast<double>(kQueries.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

int main(int argc, char** argv) {
  for (const char* p : {"RRTConnect", "AStar"}) {
    benchmark::RegisterBenchmark((std::string("env1/") + p).c_str(), BM_Env1, std::string(p))
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("circles/") + p).c_str(), BM_Circles, std::string(p))
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
