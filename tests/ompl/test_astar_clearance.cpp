// wmrnav::AStar's clearance-aware cost (docs/clearance.md) on both lattices: clearance_weight = 0
// with no floor gives the shortest lattice path, the cost moves a path off a corridor wall, the
// floor never makes a solvable query with tight start and goal unsolvable, the generic path
// says the cost is off, and the parameters go through the registry by name.
#include <gtest/gtest.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "Se2Problems.h"
#include "TestData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/PlannerRegistry.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace wmrnav;

namespace {

struct Quiet {
  Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
} quiet;

// A 12 m x 2 m corridor (walls 0.2 m thick above and below), start and goal 0.3 m off the
// lower wall: the shortest path runs along that wall.
std::shared_ptr<const Scene> corridor(const Polygon& footprint) {
  auto s = std::make_shared<Scene>();
  s->bounds = Bounds(0.0, 0.0, 12.0, 2.0);
  s->obstacles.push_back(Polygon::rectangle(12.4, 0.2, 6.0, -0.1));
  s->obstacles.push_back(Polygon::rectangle(12.4, 0.2, 6.0, 2.1));
  s->robot.footprint = footprint;
  s->start = Pose2(1.0, 0.3, 0.0);
  s->goal = Pose2(11.0, 0.3, 0.0);
  return s;
}

struct Outcome {
  bool solved = false;
  double length = 0.0, minClear = 0.0, medianClear = 0.0;
  std::string note;
  std::vector<Pose2> path;
};

Outcome plan(const std::shared_ptr<const Scene>& scene, const std::string& lattice, double weight,
             const std::string& floor) {
  auto ss = makeSimpleSetup(scene);
  auto a = std::make_shared<AStar>(ss->getSpaceInformation());
  a->setLattice(lattice);
  a->setClearanceWeight(weight);
  a->setClearanceFloor(floor);
  ss->setPlanner(a);
  Outcome o;
  o.solved = ss->solve(10.0) == ob::PlannerStatus::EXACT_SOLUTION;
  o.note = a->automaticChoices();
  if (!o.solved) return o;
  const auto& g = ss->getSolutionPath();
  for (std::size_t i = 0; i < g.getStateCount(); ++i)
    o.path.push_back(stateToPose(*ss->getStateSpace(), g.getState(i)));
  // Footprint clearance every 5 cm along the path (yaw interpolated the shorter way).
  const CollisionWorld world(*scene);
  std::vector<double> c;
  for (std::size_t i = 1; i < o.path.size(); ++i) {
    const Pose2& a = o.path[i - 1];
    const Pose2& b = o.path[i];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    o.length += len;
    const int n = std::max(1, int(std::ceil(len / 0.05)));
    for (int k = 0; k < n; ++k) {
      const double t = double(k) / n;
      c.push_back(world.clearance(Pose2(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y),
                                        a.yaw + t * angleDiff(b.yaw, a.yaw))));
    }
  }
  c.push_back(world.clearance(o.path.back()));
  std::sort(c.begin(), c.end());
  o.minClear = c.front();
  o.medianClear = c[c.size() / 2];
  return o;
}

}  // namespace

// clearance_weight = 0 without a floor: the shortest path; the default cost never shortens it.
TEST(AStarClearance, WeightZeroIsTheShortestPath) {
  for (const char* lattice : {"cell", "heading"}) {
    const auto scene = corridor(Polygon::rectangle(0.4, 0.3));
    const Outcome zero = plan(scene, lattice, 0.0, "0");
    const Outcome def = plan(scene, lattice, astar_defaults::kClearanceWeight, "auto");
    ASSERT_TRUE(zero.solved && def.solved) << lattice;
    EXPECT_NE(zero.note.find("clearance cost off"), std::string::npos) << zero.note;
    EXPECT_NE(def.note.find("clearance weight"), std::string::npos) << def.note;
    // Straight along the wall: 10 m (plus the lattice connections).
    EXPECT_NEAR(zero.length, 10.0, 0.3) << lattice;
    EXPECT_GE(def.length, zero.length - 1e-9) << lattice;
    // Deterministic: the same query gives the same path.
    const Outcome again = plan(scene, lattice, 0.0, "0");
    ASSERT_EQ(again.path.size(), zero.path.size());
    for (std::size_t i = 0; i < zero.path.size(); ++i) {
      EXPECT_EQ(again.path[i].x, zero.path[i].x);
      EXPECT_EQ(again.path[i].y, zero.path[i].y);
    }
  }
}

// The cost alone (no floor) moves the path off the wall towards the middle of the corridor.
TEST(AStarClearance, CostMovesThePathOffTheWall) {
  for (const char* lattice : {"cell", "heading"}) {
    const auto scene = corridor(Polygon::rectangle(0.4, 0.3));
    const Outcome zero = plan(scene, lattice, 0.0, "0");
    const Outcome cost = plan(scene, lattice, 1.0, "0");
    ASSERT_TRUE(zero.solved && cost.solved) << lattice;
    // Start and goal sit 0.15 m off the wall (0.3 m minus half the width); the middle of the
    // path, 1 m from both walls, has 0.85 m clearance.
    EXPECT_LT(zero.medianClear, 0.2) << lattice;
    // (any-angle on the cell lattice: the path leaves the wall on a slant, so its median is
    // lower than the 8-connected one's; measured +0.15 m)
    EXPECT_GT(cost.medianClear, zero.medianClear + 0.1) << lattice;
    // No long detour: it costs well under a metre.
    EXPECT_LT(cost.length, zero.length + 1.0) << lattice;
  }
}

// Tight start and goal (a slot barely wider than the robot at both ends) with a high floor: the
// floor must not make the query unsolvable.
TEST(AStarClearance, FloorKeepsTightQueriesSolvable) {
  auto s = std::make_shared<Scene>();
  s->bounds = Bounds(0.0, 0.0, 10.0, 4.0);
  // Start and goal pockets 0.5 m wide for a 0.4 m wide robot, opening into a 4 m hall.
  s->obstacles.push_back(Polygon::rectangle(1.5, 0.1, 0.75, 1.45));
  s->obstacles.push_back(Polygon::rectangle(1.5, 0.1, 0.75, 2.05));
  s->obstacles.push_back(Polygon::rectangle(1.5, 0.1, 9.25, 1.45));
  s->obstacles.push_back(Polygon::rectangle(1.5, 0.1, 9.25, 2.05));
  s->robot.footprint = Polygon::rectangle(0.5, 0.4);
  s->start = Pose2(0.6, 1.75, 0.0);
  s->goal = Pose2(9.4, 1.75, 0.0);
  const std::shared_ptr<const Scene> scene = s;
  for (const char* lattice : {"cell", "heading"})
    for (const char* floor : {"auto", "1"}) {
      const Outcome o = plan(scene, lattice, 0.5, floor);
      EXPECT_TRUE(o.solved) << lattice << " floor " << floor << ": " << o.note;
    }
  // The narrow_passage slot (the robot passes only heading along it) with the defaults.
  const Outcome np = plan(
      std::make_shared<const Scene>(loadScene(test::projectMap("narrow_passage.yaml").string())),
      "auto", astar_defaults::kClearanceWeight, "auto");
  EXPECT_TRUE(np.solved) << np.note;
}

// The generic validity path has no distance field: the note says the cost is off.
TEST(AStarClearance, GenericPathSaysTheCostIsOff) {
  auto ss = test::discSetup();
  auto a = std::make_shared<AStar>(ss->getSpaceInformation());
  a->setClearanceWeight(astar_defaults::kClearanceWeight);  // asked for (the default is off)
  a->setClearanceFloor("auto");
  ss->setPlanner(a);
  ASSERT_EQ(ss->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NE(a->automaticChoices().find("clearance cost off (generic validity path"),
            std::string::npos)
      << a->automaticChoices();
}

// By name, as benchmark configs and --param pass them.
TEST(AStarClearance, ParametersByName) {
  auto ss = makeSimpleSetup(corridor(Polygon::rectangle(0.4, 0.3)));
  const auto p = PlannerRegistry::instance().create("wmrnav::AStar", ss->getSpaceInformation(),
                                                    {{"clearance_weight", "0"},
                                                     {"clearance_decay", "5"},
                                                     {"clearance_range", "0.5"},
                                                     {"clearance_floor", "0.25"}});
  auto* a = dynamic_cast<AStar*>(p.get());
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->getClearanceWeight(), 0.0);
  EXPECT_EQ(a->getClearanceDecay(), 5.0);
  EXPECT_EQ(a->getClearanceRange(), 0.5);
  EXPECT_EQ(a->getClearanceFloor(), "0.25");
  EXPECT_FALSE(a->params().setParam("clearance_floor", "wide"));
  EXPECT_FALSE(a->params().setParam("clearance_floor", "1.5"));
  EXPECT_FALSE(a->params().setParam("clearance_weight", "-1"));
  EXPECT_TRUE(a->params().setParam("clearance_floor", "auto"));
  EXPECT_EQ(a->getClearanceFloor(), "auto");
}
