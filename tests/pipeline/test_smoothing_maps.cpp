// Acceptance test of the B-spline smoother on real maps: every shipped scene and every Bench-MR
// polygon map with its start/goal queries (shared/maps/BENCHMR.md 3.6), planned with wmrnav::AStar
// directly (real footprint, no safety margin: the raw path grazes obstacles, the hardest case for
// the smoother; one SimpleSetup per map so the configuration grid and validity caches are built
// once, and no margin-relaxation retries), smoothed with the pipeline's smoother options
// (PipelineOptions::smoother: shortcut on), and checked against things the smoother does not
// compute itself:
//  * collision: footprint at 1 mm arc-length steps against the obstacle polygons by exact SAT
//    (tests/smoothing/IndependentCheck.h, no FCL), and the reference point inside the bounds;
//  * continuity: every spline piece is C^{k-2} (left and right derivative limits agree at every
//    interior knot to 1e-9 relative), for k = 3 (the pipeline's) and k = 4 (same raw path);
//  * length: at most 5 % longer than A*'s raw path;
//  * ends: exactly at the start and goal poses.
// Smoother options: the pipeline's (shortcut on) with endTurnThreshold = pi / 4, k = 3 and 4;
// and the pipeline's unchanged (the curve honours the start / goal yaw up to 120 deg off), k = 3,
// checked for everything but the length bound (printed as "yaw-curve").
// Max curvature is recorded (RecordProperty "max_curvature_k3"/"_k4", and printed).
// Queries with an invalid start or goal (real footprint) would be skipped with the reason
// (printed); every Bench-MR query has a valid start and goal, and every one must get an A* path
// (a failure, not a skip). Lattice resolution: parking maps 0.1 m, warehouses 0.2 m (A*'s
// default is 0.05 m): with the 4.25 m car and the 3.78 m warehouse robot the finer lattices cost
// seconds per query, and the smoother is what is under test here, not A*'s resolution. The
// parking maps use A*'s (cell, heading) lattice with reversing and 32 headings: the car is
// parked in bays (and one parallel spot) where it cannot turn on the spot, so it backs out
// (lattice = "cell", whose robot only turns on the spot, solves 4 of the 15), and the smoother
// gets paths with cusps: it smooths each stretch of one direction of travel on its own.
#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../smoothing/IndependentCheck.h"
#include "TestData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/metrics/PathMetrics.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/SmoothedPlanner.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/pipeline/Pipeline.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/SceneLoader.h"

namespace wmrnav {
namespace {

struct Quiet {
  Quiet() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
} quiet;

struct MapCase {
  std::string name;         // test name
  std::string map;          // shipped scene (maps/) or Bench-MR file (relative to dataDir())
  bool shared = false;      // map lives in the shared data folder
  std::string footprint;    // Bench-MR footprint SVG (shared), empty = the scene's own robot
  double resolution = 0.0;  // A* lattice [m], 0 = A*'s default
  std::vector<std::pair<Pose2, Pose2>> queries;  // empty = the scene's own start/goal
  bool headingLattice = false;                   // A* lattice "heading" (32 headings)
};

// gtest prints parameters in failure messages and ctest names; the raw bytes say nothing.
void PrintTo(const MapCase& m, std::ostream* os) { *os << m.name; }

std::vector<MapCase> allMaps() {
  std::vector<MapCase> maps;
  for (const char* m : {"default", "office", "narrow_passage"})
    maps.push_back({m, std::string(m) + ".yaml", false, "", 0.0, {}});
  for (const auto& p : benchmr::polygonQueries()) {
    const std::string env = p.map;
    if (maps.back().name != env) {
      const bool parking = env.rfind("parking", 0) == 0;
      maps.push_back({env,
                      "polygon/" + env + ".svg",
                      true,
                      "polygon/" + benchmr::footprintFor(env),
                      parking ? 0.1 : 0.2,
                      {},
                      parking});
    }
    maps.back().queries.push_back({p.start, p.goal});
  }
  return maps;
}

/// Independent dense check of `path`: the reference point inside `bounds` at every checked pose,
/// and firstCollision (SAT, 1 mm steps) per consecutive pose pair against the obstacles whose
/// bounding box comes within the footprint's circumscribed radius of that pair (a pure
/// broad phase: the pruned obstacles cannot reach the footprint, so the verdict is the same as
/// testing all of them, in a fraction of the time). Empty string = free, else where it hits.
std::string denseCheck(const std::vector<Pose2>& path, const Polygon& footprint,
                       const std::vector<Polygon>& obstacles, const Bounds& bounds) {
  const double R = footprint.circumscribedRadius();
  std::vector<Bounds> boxes;
  for (const auto& o : obstacles) boxes.push_back(o.bounds());
  for (const auto& p : path)
    if (!bounds.contains(p.x, p.y)) {
      std::ostringstream s;
      s << "out of bounds at " << p.x << ", " << p.y;
      return s.str();
    }
  std::vector<Polygon> near;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Pose2 &a = path[i], &b = path[i + 1];
    const double x0 = std::min(a.x, b.x) - R, x1 = std::max(a.x, b.x) + R;
    const double y0 = std::min(a.y, b.y) - R, y1 = std::max(a.y, b.y) + R;
    near.clear();
    for (std::size_t j = 0; j < obstacles.size(); ++j)
      if (boxes[j].xmax >= x0 && boxes[j].xmin <= x1 && boxes[j].ymax >= y0 && boxes[j].ymin <= y1)
        near.push_back(obstacles[j]);
    if (near.empty()) continue;
    Pose2 at;
    if (test::firstCollision({a, b}, footprint, near, 1e-3, &at) >= 0) {
      std::ostringstream s;
      s << "collision between poses " << i << " and " << i + 1 << " at " << at.x << ", " << at.y
        << ", " << at.yaw;
      return s.str();
    }
  }
  return "";
}

/// Largest relative mismatch of the left/right limits of derivatives 0..k-2 over the interior
/// knots of `s`. Scale per derivative order: the largest |P^(d)| over the knots' limits and the
/// span midpoints, so that a derivative passing through zero at a knot is not judged by roundoff
/// alone. Also the largest relative jump of derivative k - 1 (teeth check; derivative() goes up
/// to d = 2, so only for k = 3).
struct Continuity {
  double worst = 0.0;    // max over d <= k - 2
  double jumpTop = 0.0;  // max over knots of the d = k - 1 jump (k = 3 only)
};
Continuity continuity(const BSpline& s) {
  Continuity c;
  const int k = s.order();
  const int top = std::min(2, k - 1);
  std::vector<double> knots;
  for (double t : s.knots())
    if (t > s.tMin() && t < s.tMax() && (knots.empty() || t != knots.back())) knots.push_back(t);
  std::vector<double> scale(top + 1, 0.0);
  std::vector<double> probes = knots;
  probes.push_back(s.tMin());
  probes.push_back(s.tMax());
  for (std::size_t i = 0; i + 1 < s.knots().size(); ++i)
    if (s.knots()[i + 1] > s.knots()[i]) probes.push_back(0.5 * (s.knots()[i] + s.knots()[i + 1]));
  for (double t : probes)
    for (int d = 0; d <= top; ++d)
      scale[d] =
          std::max({scale[d], s.derivative(t, d, true).norm(), s.derivative(t, d, false).norm()});
  for (double t : knots) {
    for (int d = 0; d <= top; ++d) {
      const Eigen::Vector2d L = s.derivative(t, d, true), R = s.derivative(t, d, false);
      const double rel = (L - R).norm() / std::max(scale[d], 1e-300);
      if (d <= k - 2)
        c.worst = std::max(c.worst, rel);
      else
        c.jumpTop = std::max(c.jumpTop, rel);
    }
  }
  return c;
}

/// A full turn on the spot at `p` is free (in 8 steps of 45 deg, each swept continuously).
bool canTurnOnTheSpot(const CollisionWorld& world, const Pose2& p) {
  for (int i = 0; i < 8; ++i)
    if (world.motionInCollision(Pose2(p.x, p.y, p.yaw + i * kPi / 4),
                                Pose2(p.x, p.y, p.yaw + (i + 1) * kPi / 4)))
      return false;
  return true;
}

void checkSmoothing(const SmoothingResult& r, int k, const Pose2& start, const Pose2& goal,
                    const std::vector<Pose2>& raw, const Scene& scene, const Polygon& hull,
                    const std::string& label, double* maxJump = nullptr, bool checkLength = true) {
  SCOPED_TRACE("k = " + std::to_string(k));
  ASSERT_TRUE(r.valid);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front().x, start.x);
  EXPECT_EQ(r.path.front().y, start.y);
  EXPECT_EQ(r.path.back().x, goal.x);
  EXPECT_EQ(r.path.back().y, goal.y);
  EXPECT_NEAR(angleDiff(r.path.front().yaw, start.yaw), 0.0, 1e-9);
  EXPECT_NEAR(angleDiff(r.path.back().yaw, goal.yaw), 0.0, 1e-9);

  EXPECT_EQ(denseCheck(r.path, hull, scene.obstacles, scene.bounds), "");

  // Length of the returned poses, independently summed; 5 % slack over A*.
  const double rawLength = pathLength(raw);
  const double len = pathLength(r.path);
  EXPECT_NEAR(len, r.length, 1e-6 * len);
  if (checkLength) {
    EXPECT_LE(len, 1.05 * rawLength) << "raw " << rawLength;
  }

  ASSERT_FALSE(r.pieces.empty());
  // One piece per stretch of one direction of travel, unless a fallback split one.
  EXPECT_GE(r.gearStretches, 1);
  if (r.fallbackStretches == 0) {
    EXPECT_EQ(r.pieces.size(), static_cast<std::size_t>(r.gearStretches));
  }
  double worstCont = 0.0, jump = 0.0;
  for (const BSpline& piece : r.pieces) {
    ASSERT_EQ(piece.order(), k);
    const Continuity c = continuity(piece);
    worstCont = std::max(worstCont, c.worst);
    jump = std::max(jump, c.jumpTop);
  }
  EXPECT_LE(worstCont, 1e-9);
  // Teeth (checked per map by the caller): the same comparison sees the (k-1)-th derivative
  // jump of a quadratic spline, so the left/right limits really come from different
  // polynomial pieces.
  if (k == 3 && r.maxCurvature > 0.0 && maxJump) *maxJump = std::max(*maxJump, jump);
  EXPECT_TRUE(std::isfinite(r.maxCurvature));
  const PathMetrics m = computePathMetrics(r.path);
  ::testing::Test::RecordProperty(label + "_max_curvature_k" + std::to_string(k),
                                  std::to_string(r.maxCurvature));
  std::printf(
      "[ %-12s ] k=%d raw %.2f m -> %.2f m, kappa_max %.3f 1/m (Bench-MR metric %.3f), "
      "C^%d mismatch %.1e, repairs %d, fallbacks %d, stretches %d (%d backwards), %.2f ms\n",
      label.c_str(), k, rawLength, len, r.maxCurvature, m.maxCurvature, k - 2, worstCont, r.repairs,
      r.fallbackStretches, r.gearStretches, r.reverseStretches, 1e3 * r.timeSeconds);
}

class SmoothingMaps : public ::testing::TestWithParam<MapCase> {};

TEST_P(SmoothingMaps, AStarPathsSmoothFreeContinuousAndShort) {
  const MapCase& mc = GetParam();
  Scene scene;
  if (mc.shared) {
    WMRNAV_REQUIRE_DATA(mc.map);
    WMRNAV_REQUIRE_DATA(mc.footprint);
    scene = loadScene((test::dataDir() / mc.map).string());
    scene.robot.footprint = loadFootprint((test::dataDir() / mc.footprint).string());
  } else {
    scene = loadScene(test::projectMap(mc.map).string());
  }
  std::vector<std::pair<Pose2, Pose2>> queries = mc.queries;
  if (queries.empty()) {
    ASSERT_TRUE(scene.start && scene.goal);
    queries.push_back({*scene.start, *scene.goal});
  }
  for (const auto& o : scene.obstacles)
    ASSERT_TRUE(o.isConvex()) << "SAT check needs convex obstacles";
  auto world = std::make_shared<const CollisionWorld>(scene);
  const auto scenePtr = std::make_shared<const Scene>(scene);
  SimpleSetupOptions so;
  so.setStartAndGoal = false;
  auto ss = makeSimpleSetup(scenePtr, so, world);
  auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
  if (mc.resolution > 0.0) astar->setResolution(mc.resolution);
  if (mc.headingLattice) {
    astar->setLattice("heading");
    astar->setHeadings(32);
  }
  ss->setPlanner(astar);
  ss->setup();
  // The SVG obstacles are convex hulls already; the footprint check uses the footprint's hull
  // (a superset: conservative).
  const Polygon hull = scene.robot.footprint.convexHull();
  // The pipeline's smoother, but wide turns on the spot at the very ends stay turns: A*'s paths
  // end with a turn into the goal yaw, and on parking1 #2 (2.6 m, bay to neighbouring bay)
  // honouring it with the curve instead adds a 0.5 m loop (20 %).
  BSplineSmootherOptions o3 = PipelineOptions().smoother;
  o3.endTurnThreshold = kPi / 4;
  BSplineSmootherOptions o4 = o3;
  o4.order = 4;

  int checked = 0;
  double maxJump = 0.0;
  std::string skips;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const auto& [start, goal] = queries[i];
    const std::string label = mc.name + "#" + std::to_string(i);
    SCOPED_TRACE(label);
    std::string why;
    if (!world->isValid(start))
      why = "start invalid with the footprint";
    else if (!world->isValid(goal))
      why = "goal invalid with the footprint";
    if (why.empty()) {
      const auto& space = ss->getStateSpace();
      ompl::base::ScopedState<> s0(space), s1(space);
      poseToState(*space, start, s0.get());
      poseToState(*space, goal, s1.get());
      ss->clear();
      ss->setStartAndGoalStates(s0, s1, 1e-6);
      const auto status = ss->solve(30.0);
      if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) {
        ADD_FAILURE() << "A* found no path (" << status.asString()
                      << "; start can turn on the spot: "
                      << (canTurnOnTheSpot(*world, start) ? "yes" : "no")
                      << ", goal: " << (canTurnOnTheSpot(*world, goal) ? "yes" : "no") << ")";
        continue;
      }
    }
    if (!why.empty()) {
      std::printf("[ %-12s ] skipped: %s\n", label.c_str(), why.c_str());
      skips += label + ": " + why + "; ";
      continue;
    }
    ++checked;
    const std::vector<Pose2> raw = pathToPoses(ss->getSolutionPath());
    checkSmoothing(BSplineSmoother(o3).smooth(raw, *world), 3, start, goal, raw, scene, hull, label,
                   &maxJump);
    checkSmoothing(BSplineSmoother(o4).smooth(raw, *world), 4, start, goal, raw, scene, hull,
                   label);
    // The pipeline's own setting (the curve honours start and goal yaw up to 120 deg off):
    // everything but the length bound, which a short path with wide end turns can exceed.
    checkSmoothing(BSplineSmoother(PipelineOptions().smoother).smooth(raw, *world), 3, start, goal,
                   raw, scene, hull, label + " yaw-curve", nullptr, false);
  }
  if (checked > 0) {
    EXPECT_GT(maxJump, 1e-6) << "no curved k = 3 spline with a kink in P''";
  }
  if (!skips.empty()) RecordProperty("skipped_queries", skips);
  if (checked == 0) GTEST_SKIP() << "no query with a valid start, goal and A* path: " << skips;
}

// Teeth of the dense check and its broad phase: the straight start-goal line of the default scene
// crosses wall W1 (x 5.5..6.5, y -0.5..10); a drive beside W1 with the footprint 1 mm into it is
// caught, the same drive 1 mm clear of it passes.
TEST(SmoothingMapsCheck, DenseCheckCatchesCrossingsAndGrazes) {
  const Scene scene = loadScene(test::projectMap("default.yaml").string());
  const Polygon hull = scene.robot.footprint.convexHull();
  ASSERT_NE(denseCheck({*scene.start, *scene.goal}, hull, scene.obstacles, scene.bounds), "");
  // Footprint 0.5 x 0.4 centred; heading +y it spans x +- 0.2, so its east edge is at 5.5 - gap.
  for (double gap : {0.001, -0.001}) {
    const double x = 5.5 - 0.2 - gap;
    const std::vector<Pose2> side = {{x, 2.0, kPi / 2}, {x, 2.5, kPi / 2}};
    EXPECT_EQ(denseCheck(side, hull, scene.obstacles, scene.bounds).empty(), gap > 0) << gap;
  }
  // Out of bounds is reported too.
  EXPECT_NE(denseCheck({{-0.1, 1.5, 0}, {1.5, 1.5, 0}}, hull, scene.obstacles, scene.bounds), "");
}

INSTANTIATE_TEST_SUITE_P(Maps, SmoothingMaps, ::testing::ValuesIn(allMaps()),
                         [](const ::testing::TestParamInfo<MapCase>& i) { return i.param.name; });

}  // namespace
}  // namespace wmrnav
