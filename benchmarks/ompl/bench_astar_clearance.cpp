// Issue 12 item 1: wmrnav::AStar with its DEFAULT clearance cost against the same planner with
// clearance_weight = 0 and clearance_floor = 0 (today's shortest paths), in one process, on the
// shipped scenes, the 21 Bench-MR polygon queries and the 6 ROS queries of exp3. Every run is
// cold (a fresh SimpleSetup and planner) and timed as this thread's CPU time of setup() + solve().
// Per query: the raw path's minimum and median footprint clearance (CollisionWorld::clearance
// along the path interpolated to 2000 states), the reference "best achievable" clearance and
// the time ratio.
//
// Reference: the bottleneck of the widest corridor between start and goal, capped at 0.3 m:
// the maximin over 4-connected paths on a 0.05 m grid of min(0.3, d - r_in), d the exact
// distance (CollisionWorld of the point robot) from the grid point to the obstacles, r_in the
// footprint's inscribed radius (the clearance of the footprint at its best heading, exact for a
// disc and for a rectangle aligned with the corridor). Start and goal are included (no path can
// be clearer than its ends).
//
// and min(that, the exact footprint clearance at start and at goal).
//
//   bench_astar_clearance [--runs N] [--time T] [--only SUBSTR] [--ref-res M] [--param K=V]...
// (--param: planner parameters of the "defaults" side, to compare other settings.)
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "BenchData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/grid/ClearanceCost.h"
#include "wmrnav/grid/DistanceField.h"
#include "wmrnav/grid/Lattice.h"
#include "wmrnav/metrics/PathMetrics.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/RosMapQueries.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
using namespace wmrnav;

namespace {

constexpr double kCap = 0.3;

struct Query {
  std::string label, group, mapKey;
  std::shared_ptr<const Scene> scene;
};

double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Run {
  bool solved = false;
  double ms = 0.0, length = 0.0, minClear = 0.0, medianClear = 0.0;
  std::uint64_t expansions = 0;
  std::string note;
};

std::vector<std::pair<std::string, std::string>> overrides;  // --param, the defaults run only

Run runOnce(const Query& q, bool clearance, double timeLimit, bool metrics) {
  auto ss = makeSimpleSetup(q.scene);
  auto p = std::make_shared<AStar>(ss->getSpaceInformation());
  if (!clearance) {
    p->setClearanceWeight(0.0);
    p->setClearanceFloor("0");
  } else {
    for (const auto& [k, v] : overrides)
      if (!p->params().setParam(k, v))
        std::fprintf(stderr, "bad --param %s=%s\n", k.c_str(), v.c_str());
  }
  ss->setPlanner(p);
  Run r;
  const double t0 = threadCpu();
  ss->setup();
  const auto st = ss->solve(timeLimit);
  r.ms = 1e3 * (threadCpu() - t0);
  r.solved = st == ob::PlannerStatus::EXACT_SOLUTION;
  r.expansions = p->expansions();
  r.note = p->clearanceNote();
  if (!r.solved || !metrics) return r;
  std::vector<Pose2> path;
  const auto& g = ss->getSolutionPath();
  for (std::size_t i = 0; i < g.getStateCount(); ++i)
    path.push_back(stateToPose(*ss->getStateSpace(), g.getState(i)));
  const CollisionWorld world(*q.scene);
  PathMetricsOptions o;
  o.interpolateTo = 2000;
  const PathMetrics m = computePathMetrics(path, &world, o);
  r.length = m.length;
  r.minClear = m.minClearance;
  r.medianClear = m.medianClearance;
  return r;
}

// The reference bottleneck (header comment); the exact distances are cached per map.
double referenceBottleneck(const Query& q, double res) {
  static std::map<std::string, DistanceField> cache;
  const double inscribed = CollisionWorld(*q.scene).inscribedRadius();
  const Lattice lat = Lattice::over(q.scene->bounds, res);
  auto it = cache.find(q.mapKey);
  if (it == cache.end()) {
    Scene point = *q.scene;
    point.robot.footprint = Polygon();
    const CollisionWorld world(point);
    // Beyond cap + r_in the cap decides anyway: prune farther obstacles.
    const double far = kCap + inscribed + res;
    std::vector<float> d(lat.cellCount());
    for (int y = 0; y < lat.height; ++y)
      for (int x = 0; x < lat.width; ++x) {
        const auto c = lat.centre(x, y);
        d[lat.index(x, y)] = float(world.clearance(Pose2(c.x(), c.y(), 0.0), far));
      }
    DistanceField f;
    f.assign(lat.width, lat.height, res, std::move(d));
    it = cache.emplace(q.mapKey, std::move(f)).first;
  }
  int sx, sy, gx, gy;
  lat.cellOf(q.scene->start->x, q.scene->start->y, sx, sy);
  lat.cellOf(q.scene->goal->x, q.scene->goal->y, gx, gy);
  // No path is clearer than its ends: the exact footprint clearance at the start and goal poses.
  const CollisionWorld world(*q.scene);
  const double ends = std::min(world.clearance(*q.scene->start), world.clearance(*q.scene->goal));
  return std::min(ends,
                  ClearanceCost::bottleneck(it->second, inscribed, kCap, sx, sy, gx, gy, 0.0));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

std::shared_ptr<Scene> withQuery(Scene s, const Pose2& a, const Pose2& b) {
  s.start = a;
  s.goal = b;
  return std::make_shared<Scene>(std::move(s));
}

}  // namespace

int main(int argc, char** argv) {
  double refRes = 0.05;
  bench::QueryArgs args;
  const bool parsed =
      bench::parseQueryArgs(argc, argv, args, [&](const std::string& k, const std::string& v) {
        if (k == "--ref-res") {
          refRes = std::atof(v.c_str());
        } else if (k == "--param" && v.find('=') != std::string::npos) {
          overrides.push_back({v.substr(0, v.find('=')), v.substr(v.find('=') + 1)});
        } else {
          return false;
        }
        return true;
      });
  if (!parsed) return 2;
  const int runs = args.runs;
  const double timeLimit = args.timeLimit;
  const std::string only = args.only;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto data = bench::dataDir();
  std::vector<Query> queries;
  for (const char* m : {"default.yaml", "office.yaml", "narrow_passage.yaml"}) {
    auto s = std::make_shared<Scene>(loadScene(bench::projectMap(m).string()));
    const std::string name = std::string(m).substr(0, std::string(m).find('.'));
    queries.push_back({name, "shipped", name, s});
  }
  const bool shared = std::filesystem::exists(data / "polygon" / "car.svg");
  if (!shared)
    std::fprintf(stderr, "shared data not found under %s: shipped scenes only\n",
                 data.string().c_str());
  if (shared) {
    for (const auto& q : benchmr::polygonQueries()) {
      Scene s = loadScene((data / "polygon" / (std::string(q.map) + ".svg")).string());
      s.robot.footprint = loadFootprint((data / "polygon" / benchmr::footprintFor(q.map)).string());
      const std::string map = q.map;
      queries.push_back({map + "#" + std::to_string(q.index),
                         map.rfind("parking", 0) == 0 ? "parking" : "warehouse", map,
                         withQuery(std::move(s), q.start, q.goal)});
    }
    for (const auto& r : rosmaps::rosQueries()) {
      Scene s = loadScene((data / "ros" / (std::string(r.map) + ".yaml")).string());
      s.robot.footprint = Polygon::rectangle(rosmaps::kFootprintSide, rosmaps::kFootprintSide);
      queries.push_back({"ros_" + std::string(r.map) + "#" + std::to_string(r.index), "ros",
                         std::string("ros_") + r.map, withQuery(std::move(s), r.start, r.goal)});
    }
  }
  std::printf(
      "runs %d per setting and query (cold), time limit %g s, thread CPU of setup+solve; "
      "reference grid %g m\n",
      runs, timeLimit, refRes);
  std::printf(
      "| query | bottleneck (cap 0.3) m | min clearance, defaults m | min / bottleneck | median "
      "clearance, defaults m | min clearance, weight 0 m | length defaults / weight 0 m | time "
      "defaults / weight 0 ms | ratio | expansions defaults / weight 0 | clearance note |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  double sumC = 0.0, sumZ = 0.0, worstRatio = 0.0, worstShare = 1e9;
  int n = 0, met = 0;
  std::map<std::string, std::vector<double>> groupMs;
  for (const Query& q : queries) {
    if (!only.empty() && q.label.find(only) == std::string::npos) continue;
    std::vector<double> tc, tz;
    Run c, z;
    bool allSolved = true;
    for (int i = 0; i < runs; ++i) {  // alternate the settings: drift affects both alike
      const Run a = runOnce(q, true, timeLimit, i == 0);
      const Run b = runOnce(q, false, timeLimit, i == 0);
      if (i == 0) {
        c = a;
        z = b;
      }
      allSolved = allSolved && a.solved && b.solved;
      tc.push_back(a.ms);
      tz.push_back(b.ms);
    }
    const double mc = median(tc), mz = median(tz);
    sumC += mc;
    sumZ += mz;
    groupMs[q.group].push_back(mc);
    const double ratio = mz > 0 ? mc / mz : 0.0;
    worstRatio = std::max(worstRatio, ratio);
    const double b = referenceBottleneck(q, refRes);
    const double share = b > 0 ? c.minClear / b : 1.0;
    worstShare = std::min(worstShare, share);
    ++n;
    met += c.solved && share >= 0.5;
    std::printf(
        "| %s | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f / %.2f | %.1f / %.1f | %.2f | %llu / %llu "
        "| %s%s |\n",
        q.label.c_str(), b, c.minClear, share, c.medianClear, z.minClear, c.length, z.length, mc,
        mz, ratio, static_cast<unsigned long long>(c.expansions),
        static_cast<unsigned long long>(z.expansions), c.note.c_str(),
        allSolved ? "" : " (NOT SOLVED in every run)");
    std::fflush(stdout);
  }
  std::printf("\nqueries %d, raw min clearance >= half the bottleneck: %d; worst share %.2f\n", n,
              met, worstShare);
  std::printf(
      "sum of median CPU times: defaults %.1f ms, weight 0 %.1f ms (ratio %.2f); worst "
      "per-query ratio %.2f\n",
      sumC, sumZ, sumZ > 0 ? sumC / sumZ : 0.0, worstRatio);
  for (auto& [g, v] : groupMs)
    std::printf("group %s: median %.1f ms, max %.1f ms (defaults)\n", g.c_str(), median(v),
                *std::max_element(v.begin(), v.end()));
  return 0;
}
