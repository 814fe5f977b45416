// Small SE2 planning problems on a 10 m x 10 m square, checked by user lambdas (A*'s generic
// validity path), shared by the A* planner tests.
#pragma once

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <cmath>
#include <memory>

namespace wmrnav::test {

inline std::shared_ptr<ompl::base::SE2StateSpace> square10() {
  auto space = std::make_shared<ompl::base::SE2StateSpace>();
  ompl::base::RealVectorBounds b(2);
  b.setLow(0.0);
  b.setHigh(10.0);
  space->setBounds(b);
  return space;
}

/// A disc obstacle of radius 2 at (5, 5); start (1, 1.2, 2), goal (goalX, goalY, -1).
inline std::shared_ptr<ompl::geometric::SimpleSetup> discSetup(double goalX = 9.0,
                                                               double goalY = 9.0) {
  auto space = square10();
  auto ss = std::make_shared<ompl::geometric::SimpleSetup>(space);
  ss->setStateValidityChecker([](const ompl::base::State* s) {
    const auto* se2 = s->as<ompl::base::SE2StateSpace::StateType>();
    return std::hypot(se2->getX() - 5.0, se2->getY() - 5.0) > 2.0;
  });
  ss->getSpaceInformation()->setStateValidityCheckingResolution(0.002);
  ompl::base::ScopedState<ompl::base::SE2StateSpace> start(space), goal(space);
  start->setXY(1.0, 1.2);
  start->setYaw(2.0);
  goal->setXY(goalX, goalY);
  goal->setYaw(-1.0);
  ss->setStartAndGoalStates(start, goal);
  return ss;
}

/// The goal (7, 7) enclosed by a ring 1 < r < 1.5 around it; start (1, 1): unreachable.
inline std::shared_ptr<ompl::geometric::SimpleSetup> ringSetup() {
  auto space = square10();
  auto ss = std::make_shared<ompl::geometric::SimpleSetup>(space);
  ss->setStateValidityChecker([](const ompl::base::State* s) {
    const auto* q = s->as<ompl::base::SE2StateSpace::StateType>();
    const double r = std::hypot(q->getX() - 7.0, q->getY() - 7.0);
    return r < 1.0 || r > 1.5;
  });
  ompl::base::ScopedState<ompl::base::SE2StateSpace> a(space), g(space);
  a->setXY(1.0, 1.0);
  g->setXY(7.0, 7.0);
  ss->setStartAndGoalStates(a, g);
  return ss;
}

}  // namespace wmrnav::test
