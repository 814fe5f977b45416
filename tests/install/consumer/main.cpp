// A downstream application: builds a scene in code and plans through wmrnav's OMPL adapter.
#include <iostream>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <wmrnav/ompl/SimpleSetupFactory.h>

int main() {
  wmrnav::Scene scene;
  scene.name = "consumer";
  scene.bounds = wmrnav::Bounds(0, 0, 6, 4);
  scene.obstacles.push_back(wmrnav::Polygon::rectangle(0.4, 2.5, 3.0, 1.25));
  scene.robot.footprint = wmrnav::Polygon::rectangle(0.5, 0.4);
  scene.start = wmrnav::Pose2(1.0, 1.0, 0.0);
  scene.goal = wmrnav::Pose2(5.0, 1.0, 0.0);
  auto ss = wmrnav::makeSimpleSetup(scene);
  ss->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(ss->getSpaceInformation()));
  const auto status = ss->solve(5.0);
  std::cout << "consumer: " << status.asString() << "\n";
  return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
