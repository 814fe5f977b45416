// OMPL's geometric planner harness environments (tests/ompl/OmplHarnessEnvs.h: the env1 15 x 15
// grid and the 2-D circles queries, plain ob::StateValidityChecker on a 2-D RealVectorStateSpace):
// average solve time of wmrnav::AStar (defaults) against og::RRTConnect (range 10, as OMPL's test)
// in the same process. Cold as OMPL's test: env1 = a fresh planner per iteration; circles = one
// planner, each query after clear() + clearSolutionPaths(). A run that does not solve is an error.
//
// Three CPU measures per solve (this thread's CPU time, CLOCK_THREAD_CPUTIME_ID):
//   solve_ms    planner->solve(t) alone: OMPL's "solve time";
//   harness_ms  what 2denvs.cpp times and averages: solve(t) plus its simplification of the
//               returned path (env1: PathSimplifier::reduceVertices; circles: simplify(path, 1 s));
//   Time (CPU)  the whole iteration: construction, setup, solve, destruction (env1); the queries'
//               clear() and solve (circles; "per_query" divides it by the query count).
// At exit the A* / RRTConnect ratios of the three, over every run of this process, are printed.
#include <benchmark/benchmark.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <cstdio>
#include <ctime>
#include <map>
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

double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds and solve count per (environment, planner) over the whole process: the ratios.
struct Totals {
  double solve = 0.0, harness = 0.0, iteration = 0.0;
  double solves = 0.0;
};
std::map<std::string, std::map<std::string, Totals>> g_totals;

// One timed solve as 2denvs.cpp times it; false when it did not solve exactly.
bool timedSolve(const ob::PlannerPtr& p, const ob::ProblemDefinitionPtr& pdef,
                const ob::SpaceInformationPtr& si, double limit, bool fullSimplify, double& solve,
                double& harness) {
  const double t0 = threadCpu();
  if (p->solve(limit) != ob::PlannerStatus::EXACT_SOLUTION) return false;
  const double t1 = threadCpu();
  // As the harness: the simplifier is built outside the timed part and works on a copy here, so
  // the path length counted below stays the planner's raw one.
  og::PathSimplifier sm(si);
  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  const double t2 = threadCpu();
  if (fullSimplify)
    sm.simplify(path, limit);
  else
    sm.reduceVertices(path);
  const double t3 = threadCpu();
  solve += t1 - t0;
  harness += (t1 - t0) + (t3 - t2);
  return true;
}

void addCounters(benchmark::State& state, const std::string& env, const std::string& planner,
                 double solve, double harness, double solves) {
  state.counters["solve_ms"] = 1e3 * solve / solves;
  state.counters["harness_ms"] = 1e3 * harness / solves;
  Totals& t = g_totals[env][planner];
  t.solve += solve;
  t.harness += harness;
  t.solves += solves;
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
  double solve = 0.0, harness = 0.0;
  const double start = threadCpu();
  for (auto _ : state) {
    const auto pdef = env1Problem(si);
    const auto p = makePlanner(planner, si);
    p->setProblemDefinition(pdef);
    p->setup();
    if (!timedSolve(p, pdef, si, 1.0, false, solve, harness)) {
      state.SkipWithError("not solved");
      return;
    }
    length += pdef->getSolutionPath()->length();
    if (const auto* a = dynamic_cast<const wmrnav::AStar*>(p.get())) {
      label = a->automaticChoices();
      expansions += static_cast<double>(a->expansions());
    }
  }
  g_totals["env1"][planner].iteration += threadCpu() - start;
  state.SetLabel(label);
  const double it = static_cast<double>(state.iterations());
  addCounters(state, "env1", planner, solve, harness, it);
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
  double solve = 0.0, harness = 0.0;
  const double start = threadCpu();
  for (auto _ : state) {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    setHarnessObjective(si, pdef);
    setQuery(si, pdef, kQueries[0].sx, kQueries[0].sy, kQueries[0].gx, kQueries[0].gy);
    const auto p = makePlanner(planner, si);
    p->setProblemDefinition(pdef);
    p->setup();
    for (const Query& q : kQueries) {
      setQuery(si, pdef, q.sx, q.sy, q.gx, q.gy);
      p->clear();
      pdef->clearSolutionPaths();
      if (!timedSolve(p, pdef, si, 1.0, true, solve, harness)) {
        state.SkipWithError("not solved");
        return;
      }
      length += pdef->getSolutionPath()->length();
      if (const auto* a = dynamic_cast<const wmrnav::AStar*>(p.get()))
        expansions += static_cast<double>(a->expansions());
    }
    if (const auto* a = dynamic_cast<const wmrnav::AStar*>(p.get())) label = a->automaticChoices();
  }
  g_totals["circles"][planner].iteration += threadCpu() - start;
  state.SetLabel(label);
  const double n = static_cast<double>(state.iterations() * kQueries.size());
  addCounters(state, "circles", planner, solve, harness, n);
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
  // The acceptance measure: A* against RRTConnect over all runs of this process (CPU).
  for (const auto& [env, planners] : g_totals) {
    const auto a = planners.find("AStar"), r = planners.find("RRTConnect");
    if (a == planners.end() || r == planners.end()) continue;
    const Totals& x = a->second;
    const Totals& y = r->second;
    std::printf(
        "%s A* / RRTConnect (CPU, mean over %.0f / %.0f solves): solve %.3f, harness %.3f, "
        "iteration %.3f\n",
        env.c_str(), x.solves, y.solves, (x.solve / x.solves) / (y.solve / y.solves),
        (x.harness / x.solves) / (y.harness / y.solves),
        (x.iteration / x.solves) / (y.iteration / y.solves));
  }
  return 0;
}
