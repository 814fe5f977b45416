// OMPL's own geometric planner harness (ompl/ompl tests/geometric/2d/2denvs.cpp with
// tests/base/PlannerTest.h), written again for gtest and run on wmrnav::AStar beside
// og::RRTConnect: solve-and-clear, termination, 100 runs on the env1 grid, the 2-D circles queries
// with clear() between them. Plain ob::StateValidityChecker on a 2-D RealVectorStateSpace (no
// wmrnav footprint checker), so A* runs on its generic SpaceInformation path. Behaviour only
// (status, validity, determinism); speed is in benchmarks/planning/bench_astar_ompl_harness.cpp.
#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "OmplHarnessEnvs.h"
#include "wmrnav/ompl/AStar.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using namespace wmrnav::test::harness;

using Factory = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

struct Planner {
  std::string name;
  Factory make;
  bool deterministic;
};

// The planner-level checks of 2denvs.cpp: the solution starts at the start, ends in the goal
// region, and every state and every segment is valid (checkMotion at the checking resolution).
void expectValidSolution(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef,
                         const std::string& what) {
  ASSERT_TRUE(pdef->hasExactSolution()) << what;
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  ASSERT_GE(path->getStateCount(), 2u) << what;
  EXPECT_LT(si->distance(path->getState(0), pdef->getStartState(0)), 1e-9) << what;
  double d = 0.0;
  EXPECT_TRUE(pdef->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1), &d))
      << what << " d " << d;
  for (std::size_t i = 0; i < path->getStateCount(); ++i) {
    EXPECT_TRUE(si->isValid(path->getState(i))) << what << " state " << i;
    if (i > 0) {
      EXPECT_TRUE(si->checkMotion(path->getState(i - 1), path->getState(i)))
          << what << " segment " << i;
    }
  }
}

std::vector<std::array<double, 2>> pathPoints(const ob::ProblemDefinitionPtr& pdef) {
  std::vector<std::array<double, 2>> pts;
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (std::size_t i = 0; i < path->getStateCount(); ++i) {
    const auto* v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
    pts.push_back({v[0], v[1]});
  }
  return pts;
}

void PrintTo(const Planner& p, std::ostream* os) { *os << p.name; }

bool solvedExactly(ob::PlannerStatus st) { return st == ob::PlannerStatus::EXACT_SOLUTION; }

class OmplHarness : public ::testing::TestWithParam<Planner> {
 protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

// PlannerTest::testSolveAndClear, plus: after clear() a deterministic planner gives the same path.
TEST_P(OmplHarness, SolveAndClearOnEnv1) {
  const auto si = env1Space();
  const auto pdef = env1Problem(si);
  const auto planner = GetParam().make(si);
  planner->setProblemDefinition(pdef);
  planner->setup();

  planner->clear();
  ASSERT_TRUE(solvedExactly(planner->solve(ob::timedPlannerTerminationCondition(1.0))));
  expectValidSolution(si, pdef, "first solve");
  const auto first = pathPoints(pdef);

  planner->clear();
  pdef->clearSolutionPaths();
  ASSERT_TRUE(solvedExactly(planner->solve(ob::timedPlannerTerminationCondition(1.0))));
  expectValidSolution(si, pdef, "solve after clear()");
  if (GetParam().deterministic) {
    EXPECT_EQ(pathPoints(pdef), first);
  }

  // A second solve without clear() must still succeed.
  pdef->clearSolutionPaths();
  EXPECT_TRUE(solvedExactly(planner->solve(ob::timedPlannerTerminationCondition(1.0))));
  expectValidSolution(si, pdef, "solve without clear()");

  // Short budgets in a row, then enough time: the last one must solve.
  planner->clear();
  pdef->clearSolutionPaths();
  planner->solve(ob::plannerAlwaysTerminatingCondition());
  planner->solve(0.001);
  planner->solve(0.01);
  if (!pdef->hasExactSolution()) planner->solve(0.1);
  if (!pdef->hasExactSolution()) planner->solve(ob::timedPlannerTerminationCondition(1.0));
  expectValidSolution(si, pdef, "after short budgets");
  planner->clear();
  planner->clear();
  planner->clear();
  EXPECT_FALSE(pdef->isStraightLinePathValid());  // env1's walls block the diagonal
}

// A condition that is already true: the planner returns TIMEOUT or a (valid) solution, never
// hangs, crashes or reports something else. Fresh planner, so no earlier work can be reused.
TEST_P(OmplHarness, AlwaysTerminatingConditionOnEnv1) {
  const auto si = env1Space();
  const auto pdef = env1Problem(si);
  const auto planner = GetParam().make(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus st = planner->solve(ob::plannerAlwaysTerminatingCondition());
  EXPECT_TRUE(st == ob::PlannerStatus::TIMEOUT || solvedExactly(st)) << st.asString();
  if (solvedExactly(st)) expectValidSolution(si, pdef, "always-terminating");
}

// test2DEnv, 100 times: a fresh planner per run, each must return a valid path.
TEST_P(OmplHarness, HundredRunsOnEnv1) {
  const auto si = env1Space();
  for (int run = 0; run < 100; ++run) {
    const auto pdef = env1Problem(si);
    const auto planner = GetParam().make(si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    ASSERT_TRUE(solvedExactly(planner->solve(1.0))) << "run " << run;
    expectValidSolution(si, pdef, "run " + std::to_string(run));
    if (HasFailure()) return;
  }
}

// test2DCircles: one planner, every query after clear() + clearSolutionPaths(); all must solve.
TEST_P(OmplHarness, CirclesQueriesWithClear) {
  const auto si = circlesSpace();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  const auto planner = GetParam().make(si);
  setQuery(si, pdef, kQueries[0].sx, kQueries[0].sy, kQueries[0].gx, kQueries[0].gy);
  planner->setProblemDefinition(pdef);
  planner->setup();
  for (std::size_t i = 0; i < kQueries.size(); ++i) {
    const Query& q = kQueries[i];
    setQuery(si, pdef, q.sx, q.sy, q.gx, q.gy);
    planner->clear();
    pdef->clearSolutionPaths();
    ASSERT_TRUE(solvedExactly(planner->solve(5.0))) << "query " << i;
    expectValidSolution(si, pdef, "query " + std::to_string(i));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Planners, OmplHarness,
    ::testing::Values(Planner{"AStar",
                              [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
                                return std::make_shared<wmrnav::AStar>(si);
                              },
                              true},
                      Planner{"RRTConnect",
                              [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
                                auto p = std::make_shared<og::RRTConnect>(si);
                                p->setRange(10.0);  // as 2denvs.cpp
                                return p;
                              },
                              false}),
    [](const ::testing::TestParamInfo<Planner>& i) { return i.param.name; });

}  // namespace
