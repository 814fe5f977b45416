// The two environments of OMPL's geometric planner tests (ompl/ompl tests/geometric/2d): the env1
// 15 x 15 grid and a 2-D circles field with its queries, each behind a plain
// ompl::base::StateValidityChecker on a 2-D RealVectorStateSpace. Shared by
// test_astar_ompl_harness.cpp and benchmarks/planning/bench_astar_ompl_harness.cpp.
#pragma once

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

namespace wmrnav::test::harness {

// env1 of OMPL's tests (tests/resources/env1.txt), typed in from that file: 15 x 15 cells, start
// cell (0, 0), goal cell (14, 14), 1 = occupied. As in OMPL's loader, text row i is x = i and
// column j is y = j.
inline constexpr int kEnv1N = 15;
inline constexpr std::array<const char*, kEnv1N> kEnv1 = {
    "000000110000000", "000000110000000", "000000110000000", "000000111111000", "000000000000000",
    "000000000000000", "000000000001000", "111100000001000", "111100000001000", "000000000001000",
    "000000000001000", "000000000001000", "000000000001000", "000000000001000", "000000000001000"};

// A state is valid when the cell it falls in (coordinates truncated, as OMPL's checker does) is
// free.
class GridChecker : public ompl::base::StateValidityChecker {
 public:
  using ompl::base::StateValidityChecker::StateValidityChecker;
  bool isValid(const ompl::base::State* s) const override {
    const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const int x = static_cast<int>(v[0]), y = static_cast<int>(v[1]);
    if (x < 0 || y < 0 || x >= kEnv1N || y >= kEnv1N) return false;
    return kEnv1[x][y] == '0';
  }
};

struct Disc {
  double x, y, r;
};
struct Query {
  double sx, sy, gx, gy;
};

// An equivalent of OMPL's circles2D.txt (discs + queries; the file itself was not readable here):
// 15 discs in a 30 x 30 square, every pair of neighbours at least ~1.5 apart so every query is
// solvable, and 8 start/goal pairs crossing the field, all outside the discs.
inline const std::vector<Disc> kDiscs = {{5, 5, 2},    {12, 4, 2.5},  {20, 6, 3},  {26, 3, 1.5},
                                         {4, 13, 2.5}, {11, 12, 3},   {19, 14, 2}, {25, 12, 2.5},
                                         {6, 21, 2},   {13, 20, 2.5}, {21, 22, 3}, {27, 20, 1.5},
                                         {8, 27, 2},   {16, 27, 1.5}, {24, 27, 2}};
inline const std::vector<Query> kQueries = {
    {0.5, 0.5, 29.5, 29.5}, {29.5, 0.5, 0.5, 29.5}, {1, 10, 29, 16}, {15, 0.5, 15, 29.5},
    {8, 8, 23, 17},         {16, 16, 2, 2},         {28, 8, 8, 17},  {16, 9, 17, 24}};

class CirclesChecker : public ompl::base::StateValidityChecker {
 public:
  using ompl::base::StateValidityChecker::StateValidityChecker;
  bool isValid(const ompl::base::State* s) const override {
    const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    for (const Disc& d : kDiscs)
      if (std::hypot(v[0] - d.x, v[1] - d.y) <= d.r) return false;
    return si_->satisfiesBounds(s);
  }
};

inline ompl::base::SpaceInformationPtr env1Space() {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  ompl::base::RealVectorBounds b(2);
  b.setLow(0.0);
  b.setHigh(kEnv1N - 1e-9);  // truncation maps [0, 15) onto the 15 cells
  space->setBounds(b);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<GridChecker>(si));
  si->setStateValidityCheckingResolution(0.016);  // OMPL's value for this environment
  si->setup();
  return si;
}

inline ompl::base::SpaceInformationPtr circlesSpace() {
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  ompl::base::RealVectorBounds b(2);
  b.setLow(0.0);
  b.setHigh(30.0);
  space->setBounds(b);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<CirclesChecker>(si));
  si->setStateValidityCheckingResolution(0.005);
  si->setup();
  return si;
}

inline void setQuery(const ompl::base::SpaceInformationPtr& si,
                     const ompl::base::ProblemDefinitionPtr& pdef, double sx, double sy, double gx,
                     double gy) {
  ompl::base::ScopedState<> start(si), goal(si);
  start[0] = sx;
  start[1] = sy;
  goal[0] = gx;
  goal[1] = gy;
  pdef->clearStartStates();
  pdef->setStartAndGoalStates(start, goal, 1e-3);  // OMPL's goal threshold
}

// As 2denvs.cpp: a path-length objective whose threshold any solution meets.
inline void setHarnessObjective(const ompl::base::SpaceInformationPtr& si,
                                const ompl::base::ProblemDefinitionPtr& pdef) {
  auto opt = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
  opt->setCostThreshold(opt->infiniteCost());
  pdef->setOptimizationObjective(opt);
}

inline ompl::base::ProblemDefinitionPtr env1Problem(const ompl::base::SpaceInformationPtr& si) {
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
  setHarnessObjective(si, pdef);
  setQuery(si, pdef, 0.0, 0.0, kEnv1N - 1, kEnv1N - 1);
  return pdef;
}

}  // namespace wmrnav::test::harness
