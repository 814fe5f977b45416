// Any-angle A* on the cell lattice: the footprint line of sight (LatticeValidity::cellSegment) is
// never accepted where the exact swept check collides; any-angle paths pass the exact swept check
// on the shipped scenes and the ROS exp3 queries; with a disc robot around an axis-aligned box the
// raw path is within 1 % of the analytic continuous shortest path (tangents + arc).
#include <gtest/gtest.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "TestData.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/LatticeValidity.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/SceneLoader.h"

using namespace wmrnav;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

struct MapCase {
  std::string name;
  std::string map;  // maps/<map> (shipped) or dataDir()/<map>
  bool shared = false;
  std::string footprint;  // dataDir() file, "rect30" = 0.30 x 0.30 m, "" = the scene's
  double resolution = 0.1;
};
void PrintTo(const MapCase& m, std::ostream* os) { *os << m.name; }

// Loads the case; false (with a message) when shared data is absent.
bool load(const MapCase& mc, Scene& scene, std::string& why) {
  const std::filesystem::path path =
      mc.shared ? test::dataDir() / mc.map : test::projectMap(mc.map);
  if (!std::filesystem::exists(path)) {
    why = "not found: " + path.string();
    return false;
  }
  scene = loadScene(path.string());
  if (mc.footprint == "rect30") {
    scene.robot.footprint = Polygon::rectangle(0.30, 0.30);
  } else if (!mc.footprint.empty()) {
    const auto fp = test::dataDir() / mc.footprint;
    if (!std::filesystem::exists(fp)) {
      why = "not found: " + fp.string();
      return false;
    }
    scene.robot.footprint = loadFootprint(fp.string());
  }
  return true;
}

class AnyAngleSegments : public ::testing::TestWithParam<MapCase> {};

}  // namespace

// >= 10,000 random segments between cell centres per scene: cellSegment never accepts one whose
// exact swept footprint (CollisionWorld::motionInCollision, heading along it) collides.
TEST_P(AnyAngleSegments, NeverAcceptedWhereTheExactSweptCheckCollides) {
  const MapCase& mc = GetParam();
  Scene scene;
  std::string why;
  if (!load(mc, scene, why)) GTEST_SKIP() << why;
  auto sceneP = std::make_shared<const Scene>(scene);
  auto world = std::make_shared<const CollisionWorld>(scene);
  SimpleSetupOptions so;
  so.setStartAndGoal = false;
  auto ss = makeSimpleSetup(sceneP, so, world);
  const ob::SpaceInformationPtr si = ss->getSpaceInformation();
  si->setup();
  const Bounds& b = scene.bounds;
  const Lattice lat = Lattice::over(b, mc.resolution);
  auto v = LatticeValidity::make(si, lat, true, 0);
  ASSERT_TRUE(v->fast());
  ASSERT_TRUE(v->prepare({}));
  const ob::PlannerTerminationCondition never([] { return false; });
  v->begin(never);
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> ux(0, lat.width - 1), uy(0, lat.height - 1);
  // Segments up to ~3 m: long enough to be shortcuts, short enough to end near obstacles often.
  const int reach = std::max(2, static_cast<int>(3.0 / mc.resolution));
  std::uniform_int_distribution<int> ud(-reach, reach);
  int accepted = 0, rejected = 0, unsound = 0, tried = 0;
  while (tried < 10000) {
    const int x0 = ux(rng), y0 = uy(rng);
    const int x1 = x0 + ud(rng), y1 = y0 + ud(rng);
    if (!lat.inside(x1, y1) || (x0 == x1 && y0 == y1)) continue;
    const double yaw = LatticeValidity::segmentYaw(x0, y0, x1, y1);
    const Eigen::Vector2d a = lat.centre(x0, y0), c = lat.centre(x1, y1);
    const Pose2 pa(a.x(), a.y(), yaw), pc(c.x(), c.y(), yaw);
    if (world->inCollision(pa)) continue;  // the search starts segments at reached cells only
    ++tried;
    const bool ok = v->cellSegment(x0, y0, x1, y1);
    const bool collides = world->motionInCollision(pa, pc);
    if (ok) {
      ++accepted;
      if (collides) {
        ++unsound;
        ADD_FAILURE() << mc.name << ": segment (" << x0 << ", " << y0 << ") -> (" << x1 << ", "
                      << y1 << ") accepted but the swept footprint collides";
      }
    } else {
      ++rejected;
    }
  }
  EXPECT_EQ(unsound, 0);
  EXPECT_GT(accepted, 100);  // the test can fail both ways
  EXPECT_GT(rejected, 100);
  std::printf("[ %-14s ] %d segments: %d accepted, %d rejected, %llu exact checks\n",
              mc.name.c_str(), tried, accepted, rejected,
              static_cast<unsigned long long>(v->exactChecks()));
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, AnyAngleSegments,
    ::testing::Values(MapCase{"default", "default.yaml", false, "", 0.1},
                      MapCase{"office", "office.yaml", false, "", 0.1},
                      MapCase{"narrow_passage", "narrow_passage.yaml", false, "", 0.075},
                      MapCase{"warehouse", "polygon/warehouse.svg", true,
                              "polygon/warehouse_robot.svg", 0.2},
                      MapCase{"ros_warehouse", "ros/warehouse.yaml", true, "rect30", 0.075}),
    [](const auto& info) { return info.param.name; });

namespace {

struct Query {
  Pose2 start, goal;
};

// Plans with wmrnav::AStar on the cell lattice (any_angle as given; clearance cost off unless
// asked) and checks every motion of the returned path with the exact swept check. Returns the path
// length, -1 when not solved.
double planAndCheck(const std::shared_ptr<const Scene>& scene, const Query& q, bool anyAngle,
                    const std::string& what, double resolution = 0.0, bool clearanceCost = false) {
  auto world = std::make_shared<const CollisionWorld>(*scene);
  SimpleSetupOptions so;
  so.setStartAndGoal = false;
  auto ss = makeSimpleSetup(scene, so, world);
  const ob::StateSpace& space = *ss->getStateSpace();
  ob::ScopedState<> s(ss->getStateSpace()), g(ss->getStateSpace());
  poseToState(space, q.start, s.get());
  poseToState(space, q.goal, g.get());
  ss->setStartAndGoalStates(s, g, 1e-6);
  auto planner = std::make_shared<AStar>(ss->getSpaceInformation());
  planner->setLattice("cell");
  planner->setAnyAngle(anyAngle);
  if (resolution > 0.0) planner->setResolution(resolution);
  if (!clearanceCost) {  // shortest paths: clearance_weight 0, no floor
    planner->setClearanceWeight(0.0);
    planner->setClearanceFloor("0");
  }
  ss->setPlanner(planner);
  const ob::PlannerStatus st = ss->solve(10.0);
  if (st != ob::PlannerStatus::EXACT_SOLUTION) {
    ADD_FAILURE() << what << ": " << st.asString() << " " << planner->lastFailure();
    return -1.0;
  }
  const og::PathGeometric& path = ss->getSolutionPath();
  EXPECT_NE(planner->automaticChoices().find(anyAngle ? "any_angle on" : "any_angle off"),
            std::string::npos)
      << planner->automaticChoices();
  // The any-angle search itself finds the path where the 8-connected one does (session 5: with
  // the clearance floor it exhausted on the ROS queries and the 8-connected search ran after it).
  if (anyAngle)
    EXPECT_EQ(planner->automaticChoices().find("8-connected used"), std::string::npos)
        << what << ": " << planner->automaticChoices();
  double len = 0.0;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const Pose2 a = stateToPose(space, path.getState(i - 1));
    const Pose2 b = stateToPose(space, path.getState(i));
    EXPECT_FALSE(world->motionInCollision(a, b))
        << what << ": motion " << i << " of the path collides (exact swept check)";
    len += std::hypot(b.x - a.x, b.y - a.y);
  }
  return len;
}

}  // namespace

TEST(AStarAnyAngle, PathsPassTheExactSweptCheckOnShippedScenesAndRosQueries) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  struct Case {
    std::string name, map;
    bool shared;
    std::vector<Query> queries;  // empty: the scene's own start and goal
  };
  const std::vector<Case> cases = {
      {"default", "default.yaml", false, {}},
      {"office", "office.yaml", false, {}},
      {"narrow_passage", "narrow_passage.yaml", false, {}},
      {"ros_warehouse",
       "ros/warehouse.yaml",
       true,
       {{{-12.0, -20.0, 1.5708}, {12.0, 15.0, 0.0}},
        {{-5.5, -10.0, 1.5708}, {2.0, -10.0, -1.5708}}}},
      {"ros_depot",
       "ros/depot.yaml",
       true,
       {{{2.0, 2.0, 0.0}, {28.0, 13.0, 0.0}}, {{17.0, 3.2, 1.5708}, {5.0, 12.0, 3.14159}}}},
      {"ros_tb3_sandbox",
       "ros/tb3_sandbox.yaml",
       true,
       {{{-2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}}, {{-0.55, -2.0, 1.5708}, {0.55, 2.0, 1.5708}}}},
  };
  int planned = 0;
  for (const Case& c : cases) {
    Scene scene;
    std::string why;
    if (!load({c.name, c.map, c.shared, c.shared ? "rect30" : "", 0.1}, scene, why)) {
      std::printf("[ skipped ] %s: %s\n", c.name.c_str(), why.c_str());
      continue;
    }
    std::vector<Query> qs = c.queries;
    if (qs.empty()) qs.push_back({*scene.start, *scene.goal});
    auto sp = std::make_shared<const Scene>(scene);
    for (std::size_t i = 0; i < qs.size(); ++i) {
      const std::string what = c.name + " #" + std::to_string(i);
      const double on = planAndCheck(sp, qs[i], true, what);
      const double off = planAndCheck(sp, qs[i], false, what + " (8-connected)");
      // With the default clearance cost too: shortcuts then cost their integrated extra cost.
      EXPECT_GT(planAndCheck(sp, qs[i], true, what + " (clearance cost)", 0.0, true), 0.0);
      if (on < 0 || off < 0) continue;
      ++planned;
      EXPECT_LE(on, off * 1.0001) << what << ": any-angle longer than 8-connected";
      std::printf("[ %-18s ] raw length any-angle %.3f m, 8-connected %.3f m\n", what.c_str(), on,
                  off);
    }
  }
  EXPECT_GE(planned, 3);
}

// A disc robot (radius r) around one axis-aligned square box, start and goal on opposite sides:
// the continuous shortest path is two tangents to the box grown by r plus an arc around the
// nearer corner (analytic), and the raw any-angle path must be within 1 % of it.
TEST(AStarAnyAngle, WithinOnePercentOfTheContinuousShortestPathAroundABox) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const double r = 0.25, half = 1.5;  // box [-1.5, 1.5]^2
  Scene scene;
  scene.bounds = Bounds(-6.0, -6.0, 6.0, 6.0);
  scene.obstacles.push_back(Polygon::rectangle(2 * half, 2 * half));
  // A 32-gon inscribed in the disc of radius r/cos(pi/32) contains the disc: the robot reaches
  // at most that much more; the analytic reference uses the circumscribed radius.
  std::vector<Polygon::Point> disc;
  const int n = 32;
  for (int k = 0; k < n; ++k)
    disc.push_back({r * std::cos(2 * kPi * k / n), r * std::sin(2 * kPi * k / n)});
  scene.robot.footprint = Polygon(disc);
  // The polygon lies between the discs of radius r cos(pi / n) and r: the continuous optimum
  // for it lies between the two discs' optima; the lower one is the reference.
  const double R = r * std::cos(kPi / n);
  auto sp = std::make_shared<const Scene>(scene);
  // Start and goal such that the straight line crosses the box.
  const std::vector<Query> qs = {{{-5.0, -0.5, 0.0}, {5.0, 0.8, 0.0}},
                                 {{-4.5, -4.0, 0.0}, {4.0, 4.5, 0.0}},
                                 {{-4.0, 4.0, 0.0}, {3.0, -4.5, 0.0}}};
  // Shortest path around a convex obstacle (the box grown by R: a rounded square): the shorter
  // of the two taut strings, computed by walking corner discs (exact for the rounded square).
  auto shortest = [&](const Pose2& s, const Pose2& g) {
    // Sample the rounded square's boundary densely and compute the shortest path around it as
    // the shorter of the two convex-hull walks of {s, g, boundary}: the taut string.
    std::vector<Eigen::Vector2d> pts;
    const int m = 2000;
    for (int k = 0; k < 4; ++k) {
      const double cx = (k == 0 || k == 3) ? half : -half, cy = (k < 2) ? half : -half;
      const double a0 = k * kPi / 2;
      for (int j = 0; j <= m; ++j) {
        const double a = a0 + (kPi / 2) * j / m;
        pts.push_back({cx + R * std::cos(a), cy + R * std::sin(a)});
      }
    }
    // Hull of pts + s + g, then the two boundary walks from s to g.
    pts.push_back({s.x, s.y});
    pts.push_back({g.x, g.y});
    std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
      return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
    };
    std::vector<Eigen::Vector2d> h(2 * pts.size());
    std::size_t k = 0;
    for (const auto& p : pts) {
      while (k >= 2 && cross(h[k - 2], h[k - 1], p) <= 0) --k;
      h[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
      while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
      h[k++] = pts[i];
    }
    h.resize(k - 1);
    std::size_t is = 0, ig = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
      if ((h[i] - Eigen::Vector2d(s.x, s.y)).norm() < 1e-12) is = i;
      if ((h[i] - Eigen::Vector2d(g.x, g.y)).norm() < 1e-12) ig = i;
    }
    double w1 = 0.0, w2 = 0.0;
    for (std::size_t i = is; i != ig; i = (i + 1) % h.size())
      w1 += (h[(i + 1) % h.size()] - h[i]).norm();
    for (std::size_t i = ig; i != is; i = (i + 1) % h.size())
      w2 += (h[(i + 1) % h.size()] - h[i]).norm();
    return std::min(w1, w2);
  };
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const double ref = shortest(qs[i].start, qs[i].goal);
    const double straight = std::hypot(qs[i].goal.x - qs[i].start.x, qs[i].goal.y - qs[i].start.y);
    ASSERT_GT(ref, straight + 0.05) << "query " << i << " must go around the box";
    const double on = planAndCheck(sp, qs[i], true, "box #" + std::to_string(i), 0.05);
    const double off = planAndCheck(sp, qs[i], false, "box #" + std::to_string(i), 0.05);
    ASSERT_GT(on, 0.0);
    EXPECT_GE(on, ref * (1.0 - 1e-6)) << "query " << i << ": shorter than the continuous optimum";
    EXPECT_LE(on, ref * 1.01) << "query " << i << ": any-angle not within 1 %";
    std::printf("[ box #%zu ] continuous %.4f m, any-angle %.4f m (%.2f %%), 8-connected %.4f m\n",
                i, ref, on, 100.0 * (on / ref - 1.0), off);
  }
}
