// OMPL's geometric planner harness environments (tests/ompl/OmplHarnessEnvs.h: the env1 15 x 15
// grid and the 2-D circles queries, plain ob::StateValidityChecker on a 2-D RealVectorStateSpace):
// average solve time of wmrnav::AStar (defaults) against og::RRTConnect (range 10, as OMPL's test)
// in the same process. Cold as OMPL's test: env1 = a fresh planner per iteration; circles = one
// planner, each query after clear() + clearSolutionPaths(). A run that does not solve is an error.
//
// Three CPU measures per solve (this thread's CPU time, CLOCK_THREAD_CPUTIME_ID):
//   solve_ms      planner->solve(t) alone: the solve time;
//   harness_ms    what 2denvs.cpp times and averages: solve(t) plus its simplification of the
//                 returned path (env1: PathSimplifier::reduceVertices; circles: simplify(path, 1
//                 s));
//   iteration_ms  the run without that simplification: construction, setup, solve, destruction
//                 (env1: a fresh planner per solve); setup and the queries' clear() + solve
//                 (circles).
// `<env>/<planner>` runs one planner; `<env>/paired` runs A* and RRTConnect alternately (ABBA) in
// every iteration, so both see the same machine load, and reports A* / RRTConnect of the three
// measures (ratio_*): the acceptance figure (median over --benchmark_repetitions).
#include <benchmark/benchmark.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <ctime>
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

// CPU seconds and path figures accumulated over solves.
struct Run {
  double solve = 0.0, harness = 0.0, iteration = 0.0, solves = 0.0;
  double length = 0.0, vertices = 0.0, expansions = 0.0;
  std::string label;
};

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "AStar") return std::make_shared<wmrnav::AStar>(si);
  auto p = std::make_shared<og::RRTConnect>(si);
  p->setRange(10.0);
  return p;
}

// One solve as 2denvs.cpp times it; false when it did not solve exactly. Returns in `extra` the
// CPU time of the simplification block, which the iteration measure leaves out.
bool timedSolve(const ob::PlannerPtr& p, const ob::ProblemDefinitionPtr& pdef,
                const ob::SpaceInformationPtr& si, bool fullSimplify, Run& r, double& extra) {
  const double t0 = threadCpu();
  if (p->solve(1.0) != ob::PlannerStatus::EXACT_SOLUTION) return false;  // OMPL's SOLUTION_TIME
  const double t1 = threadCpu();
  // The simplifier is built outside the timed part, as in the harness; it works on a copy, so
  // the length counted stays the planner's own.
  const auto& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
  og::PathSimplifier sm(si);
  og::PathGeometric path(solution);
  const double t2 = threadCpu();
  if (fullSimplify)
    sm.simplify(path, 1.0);
  else
    sm.reduceVertices(path);
  const double t3 = threadCpu();
  r.solve += t1 - t0;
  r.harness += (t1 - t0) + (t3 - t2);
  r.solves += 1.0;
  r.length += solution.length();
  r.vertices += static_cast<double>(solution.getStateCount());
  if (const auto* a = dynamic_cast<const wmrnav::AStar*>(p.get())) {
    r.expansions += static_cast<double>(a->expansions());
    if (r.label.empty()) r.label = a->automaticChoices();
  }
  extra += threadCpu() - t1;
  return true;
}

// env1: a fresh planner (construction, setup, solve, destruction), as OMPL's test2DEnv.
bool env1Once(const std::string& planner, const ob::SpaceInformationPtr& si, Run& r) {
  const double start = threadCpu();
  double extra = 0.0;
  bool ok;
  {
    const auto pdef = env1Problem(si);
    const auto p = makePlanner(planner, si);
    p->setProblemDefinition(pdef);
    p->setup();
    ok = timedSolve(p, pdef, si, false, r, extra);
  }
  r.iteration += threadCpu() - start - extra;
  return ok;
}

// circles: one planner for all queries, clear() + clearSolutionPaths() before each, as OMPL's
// test2DCircles.
bool circlesOnce(const std::string& planner, const ob::SpaceInformationPtr& si, Run& r) {
  const double start = threadCpu();
  double extra = 0.0;
  bool ok = true;
  {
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
      if (!(ok = timedSolve(p, pdef, si, true, r, extra))) break;
    }
  }
  r.iteration += threadCpu() - start - extra;
  return ok;
}

using Once = bool (*)(const std::string&, const ob::SpaceInformationPtr&, Run&);

struct Env {
  ob::SpaceInformationPtr (*space)();
  Once once;
};

void BM_Single(benchmark::State& state, Env env, std::string planner) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto si = env.space();
  // Count the checker's si->isValid calls (the counter "states": validity work that does not
  // depend on who subdivides motions; wmrnav::AStar runs OMPL's DiscreteMotionValidator
  // subdivision itself, so "motions" counts only si->checkMotion calls). Both include the
  // harness's simplification.
  unsigned long* calls = nullptr;
  if (env.space == &env1Space)
    calls = &countStates<GridChecker>(si)->calls;
  else
    calls = &countStates<CirclesChecker>(si)->calls;
  const auto mv = si->getMotionValidator();
  const unsigned motions0 = mv->getValidMotionCount() + mv->getInvalidMotionCount();
  Run r;
  for (auto _ : state)
    if (!env.once(planner, si, r)) {
      state.SkipWithError("not solved");
      return;
    }
  state.SetLabel(r.label);
  const double n = r.solves;
  state.counters["solve_ms"] = 1e3 * r.solve / n;
  state.counters["harness_ms"] = 1e3 * r.harness / n;
  state.counters["iteration_ms"] = 1e3 * r.iteration / n;
  state.counters["length"] = r.length / n;
  state.counters["vertices"] = r.vertices / n;
  state.counters["expansions"] = r.expansions / n;
  state.counters["motions"] =
      (mv->getValidMotionCount() + mv->getInvalidMotionCount() - motions0) / n;
  state.counters["states"] = static_cast<double>(*calls) / n;
}

void BM_Paired(benchmark::State& state, Env env) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto si = env.space();
  Run a, r;
  bool astarFirst = true;
  for (auto _ : state) {
    const bool ok = astarFirst ? env.once("AStar", si, a) && env.once("RRTConnect", si, r)
                               : env.once("RRTConnect", si, r) && env.once("AStar", si, a);
    if (!ok) {
      state.SkipWithError("not solved");
      return;
    }
    astarFirst = !astarFirst;
  }
  state.SetLabel(a.label);
  state.counters["ratio_solve"] = (a.solve / a.solves) / (r.solve / r.solves);
  state.counters["ratio_harness"] = (a.harness / a.solves) / (r.harness / r.solves);
  state.counters["ratio_iteration"] = (a.iteration / a.solves) / (r.iteration / r.solves);
  state.counters["astar_solve_ms"] = 1e3 * a.solve / a.solves;
  state.counters["rrtc_solve_ms"] = 1e3 * r.solve / r.solves;
}

}  // namespace

int main(int argc, char** argv) {
  const std::pair<const char*, Env> envs[] = {{"env1", {&env1Space, &env1Once}},
                                              {"circles", {&circlesSpace, &circlesOnce}}};
  for (const auto& [name, env] : envs) {
    for (const char* p : {"RRTConnect", "AStar"})
      benchmark::RegisterBenchmark((std::string(name) + "/" + p).c_str(), BM_Single, env,
                                   std::string(p))
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string(name) + "/paired").c_str(), BM_Paired, env)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
