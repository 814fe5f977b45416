// Issue 12 acceptance: clearance of A* + B-spline with DEFAULT settings against the best
// achievable clearance of each query, and A*'s planning time with its defaults against
// clearance_weight = 0.
//
// Queries: the shipped scenes (maps/default.yaml, office.yaml, narrow_passage.yaml, their own
// robot / start / goal), the Bench-MR warehouse and warehouse2 queries (BenchMrQueries.h,
// warehouse_robot.svg) and the 6 ROS queries of benchmarks/configs/exp3_ros.yaml (0.30 m square).
//
// Best achievable clearance b (the bottleneck clearance of the widest corridor between start
// and goal, capped at kCap = 0.3 m), certified from below: m is feasible when A* (defaults, but
// clearance_weight = 0: pure feasibility) finds a path for the footprint grown by m (a round
// buffer: boost's round joins, 64 chords per circle, lie inside the true Minkowski sum with the
// disc), start and goal included; the lattice is retried at half the automatic resolution
// before m counts as infeasible. A found path is re-measured with the exact checker (its
// clearance for the real footprint, pathClearance, may exceed m). Bisection on [0, kCap] down
// to kResolution: b = the largest certified clearance; the true value is below the first
// infeasible m (up to the lattice's incompleteness, which can only make b lower).
// Smoothed: wmrnav::Smoothed(wmrnav::AStar) with all defaults (OMPL wrapper, as in the
// benchmarks), min / median footprint clearance of its path by computePathMetrics (500 states,
// CollisionWorld::clearance) and the exact continuous minimum (pathClearance). Pass: min >=
// 0.5 b. Time: wmrnav::AStar alone, defaults vs clearance_weight = 0, cold (fresh SimpleSetup
// and planner), thread CPU of setup() + solve(), runs interleaved, medians.
//
//   bench_clearance [--runs N] [--only SUBSTR] [--time-only 1]
// --time-only 1: only the time columns (defaults / clearance_weight 0, with expansions), for quick
// A/B iterations on the planner's speed.
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <boost/geometry.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "BenchData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/collision/PathClearance.h"
#include "wmrnav/metrics/PathMetrics.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/PlannerRegistry.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
namespace bg = boost::geometry;
using namespace wmrnav;

namespace {

constexpr double kCap = 0.3;          // [m] the acceptance's cap
constexpr double kResolution = 0.01;  // [m] bisection stops at this bracket width
constexpr double kTimeLimit = 10.0;   // [s] per solve

struct Query {
  std::string label;
  std::shared_ptr<const Scene> scene;
};

/// The footprint grown by m with round joins (chords inside the arcs: an inner approximation of
/// the Minkowski sum with the disc, so feasibility is not understated). A point becomes a disc.
Polygon roundBuffer(const Polygon& fp, double m) {
  using BgPoint = bg::model::d2::point_xy<double>;
  using BgPolygon = bg::model::polygon<BgPoint>;
  if (m <= 0.0) return fp;
  bg::model::multi_polygon<BgPolygon> out;
  const bg::strategy::buffer::distance_symmetric<double> dist(m);
  const bg::strategy::buffer::join_round join(64);
  const bg::strategy::buffer::end_round end(64);
  const bg::strategy::buffer::point_circle circle(64);
  const bg::strategy::buffer::side_straight side;
  if (fp.vertices().size() < 3) {
    bg::buffer(BgPoint(0, 0), out, dist, side, join, end, circle);
  } else {
    BgPolygon p;
    std::vector<Eigen::Vector2d> v = fp.vertices();
    for (const auto& q : v) bg::append(p.outer(), BgPoint(q.x(), q.y()));
    bg::append(p.outer(), BgPoint(v.front().x(), v.front().y()));
    bg::correct(p);
    bg::buffer(p, out, dist, side, join, end, circle);
  }
  std::vector<Eigen::Vector2d> r;
  for (const auto& q : out.front().outer()) r.emplace_back(q.x(), q.y());
  r.pop_back();  // closing point
  Polygon g(std::move(r));
  g.normalise();
  return g;
}

std::vector<Pose2> solutionPoses(ompl::geometric::SimpleSetup& ss) {
  return pathToPoses(ss.getSolutionPath());
}

/// A* (defaults; clearance_weight = 0 when the planner has it) for the footprint grown by m;
/// on success the path's exact clearance for the real footprint, else -1.
double feasible(const Query& q, const CollisionWorld& real, double m, double resolutionFactor) {
  auto s = std::make_shared<Scene>(*q.scene);
  s->robot.footprint = roundBuffer(q.scene->robot.footprint, m);
  auto world = std::make_shared<const CollisionWorld>(*s);
  if (!world->isValid(*s->start) || !world->isValid(*s->goal)) return -1.0;
  auto ss = makeSimpleSetup(s, {}, world);
  auto a = std::make_shared<AStar>(ss->getSpaceInformation());
  a->params().setParam("clearance_weight", "0");
  ss->setPlanner(a);
  ss->setup();
  if (resolutionFactor != 1.0) {
    a->setResolution(a->getResolution() * resolutionFactor);
    ss->setup();
  }
  if (ss->solve(kTimeLimit) != ob::PlannerStatus::EXACT_SOLUTION) return -1.0;
  return pathClearance(solutionPoses(*ss), real, kCap);
}

struct Best {
  double value = 0.0, infeasible = kCap;  // certified clearance; first infeasible margin
  int solves = 0;
};

Best bestClearance(const Query& q, const CollisionWorld& real) {
  Best b;
  auto test = [&](double m) {
    for (double f : {1.0, 0.5}) {
      ++b.solves;
      const double c = feasible(q, real, m, f);
      if (c >= 0.0) return c;
    }
    return -1.0;
  };
  const double top = test(kCap);
  if (top >= 0.0) {
    b.value = std::max(top, kCap);  // capped: a path keeping kCap exists
    b.infeasible = kCap;
    return b;
  }
  double lo = std::max(0.0, test(0.0)), hi = kCap;
  while (hi - lo > kResolution) {
    const double mid = 0.5 * (lo + hi);
    const double c = test(mid);
    if (c >= 0.0)
      lo = std::max(mid, std::min(c, hi));
    else
      hi = mid;
  }
  b.value = lo;
  b.infeasible = hi;
  return b;
}

struct Timed {
  bool solved = false;
  double ms = 0.0;
  std::uint64_t expansions = 0;
  double cost = NAN;    // A*'s search cost [m] (AStar::lastSearchCost)
  double length = NAN;  // the raw path's length [m]
};

/// One cold A* run (fresh SimpleSetup and planner) with the given parameters set on top of the
/// defaults.
Timed timeAStar(const Query& q, const std::vector<std::pair<std::string, std::string>>& params) {
  auto ss = makeSimpleSetup(q.scene);
  auto a = std::make_shared<AStar>(ss->getSpaceInformation());
  for (const auto& [k, v] : params)
    if (!a->params().setParam(k, v)) {
      std::fprintf(stderr, "wmrnav::AStar: cannot set parameter %s = %s\n", k.c_str(), v.c_str());
      std::exit(1);
    }
  ss->setPlanner(a);
  Timed t;
  const double t0 = bench::threadCpu();
  ss->setup();
  t.solved = ss->solve(kTimeLimit) == ob::PlannerStatus::EXACT_SOLUTION;
  t.ms = 1e3 * (bench::threadCpu() - t0);
  t.expansions = a->expansions();
  t.cost = a->lastSearchCost();
  if (t.solved) t.length = ss->getSolutionPath().length();
  return t;
}
Timed timeAStar(const Query& q, bool zeroCost) {
  if (zeroCost) return timeAStar(q, {{"clearance_weight", "0"}});
  return timeAStar(q, std::vector<std::pair<std::string, std::string>>{});
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return NAN;
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

std::vector<Query> loadQueries() {
  std::vector<Query> queries;
  for (const char* f : {"default.yaml", "office.yaml", "narrow_passage.yaml"}) {
    auto s = std::make_shared<Scene>(loadScene(bench::projectMap(f).string()));
    queries.push_back({std::string(f).substr(0, std::string(f).size() - 5), s});
  }
  const auto data = bench::dataDir();
  if (!std::filesystem::exists(data / "polygon" / "warehouse.svg")) {
    std::fprintf(stderr, "shared data not found under %s: the shipped scenes only\n",
                 data.string().c_str());
    return queries;
  }
  for (const auto& q : benchmr::polygonQueries()) {
    const std::string map = q.map;
    if (map.rfind("warehouse", 0) != 0) continue;
    auto s = std::make_shared<Scene>(loadScene((data / "polygon" / (map + ".svg")).string()));
    s->robot.footprint = loadFootprint((data / "polygon" / benchmr::footprintFor(map)).string());
    s->start = q.start;
    s->goal = q.goal;
    queries.push_back({map + "#" + std::to_string(q.index), s});
  }
  // benchmarks/configs/exp3_ros.yaml
  for (const auto& r : rosmaps::rosQueries())
    queries.push_back({bench::rosQueryLabel(r), bench::rosQueryScene(data, r)});
  return queries;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 3;
  bool timeOnly = false;
  std::string only;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--runs")
      runs = std::max(1, std::atoi(v.c_str()));
    else if (k == "--only")
      only = v;
    else if (k == "--time-only")
      timeOnly = v != "0";
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  // LOG_NONE: infeasible margins make A* log "invalid start" errors, which are expected here.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  if (timeOnly) {
    // Defaults, clearance_weight 0, and defaults with cost_heuristic 0 (the norm heuristic: the
    // same optimal cost, the A/B of the cost-to-go heuristic), interleaved.
    std::printf(
        "| query | A* ms (defaults) | A* ms (clearance_weight 0) | ratio | A* ms (defaults, "
        "cost_heuristic 0) | expansions (defaults / weight 0 / cost_heuristic 0) | cost m "
        "(defaults / cost_heuristic 0) | raw length m (defaults / cost_heuristic 0) | solved "
        "|\n|---|---:|---:|---:|---:|---:|---:|---:|:---:|\n");
    double totalD = 0.0, totalZ = 0.0, totalN = 0.0, worst = 0.0;
    for (const Query& q : loadQueries()) {
      if (!only.empty() && q.label.find(only) == std::string::npos) continue;
      std::vector<double> td, tz, tn;
      Timed d, z, nh;
      bool solved = true;
      for (int i = 0; i < runs; ++i) {
        d = timeAStar(q, false);
        z = timeAStar(q, true);
        nh = timeAStar(q, {{"cost_heuristic", "0"}});
        solved = solved && d.solved && z.solved && nh.solved;
        td.push_back(d.ms);
        tz.push_back(z.ms);
        tn.push_back(nh.ms);
      }
      const double md = median(td), mz = median(tz), mn = median(tn);
      totalD += md;
      totalZ += mz;
      totalN += mn;
      worst = std::max(worst, md / mz);
      std::printf(
          "| %s | %.1f (max %.1f) | %.1f | %.2f | %.1f (max %.1f) | %llu / %llu / %llu | %.4f / "
          "%.4f | %.3f / %.3f | %s |\n",
          q.label.c_str(), md, *std::max_element(td.begin(), td.end()), mz, md / mz, mn,
          *std::max_element(tn.begin(), tn.end()), static_cast<unsigned long long>(d.expansions),
          static_cast<unsigned long long>(z.expansions),
          static_cast<unsigned long long>(nh.expansions), d.cost, nh.cost, d.length, nh.length,
          solved ? "yes" : "NO");
      std::fflush(stdout);
    }
    std::printf(
        "\nsum of medians: defaults %.1f ms, clearance_weight 0 %.1f ms (ratio %.2f, worst "
        "per-query %.2f), cost_heuristic 0 %.1f ms\n",
        totalD, totalZ, totalZ > 0 ? totalD / totalZ : NAN, worst, totalN);
    return 0;
  }
  const double tStart = bench::threadCpu();
  std::printf(
      "best = certified bottleneck clearance (bisection to %.2f m, cap %.2f m); smoothed = "
      "wmrnav::Smoothed(wmrnav::AStar), defaults; time: wmrnav::AStar setup+solve thread CPU, "
      "cold, median of %d\n\n",
      kResolution, kCap, runs);
  std::printf(
      "| query | best [m] | infeasible at [m] | raw A* min [m] | smoothed min [m] | smoothed "
      "exact min [m] | smoothed median [m] | min / best | pass | smoothed min, keep_clearance 0 "
      "[m] | A* ms (defaults) | A* ms (clearance_weight 0) | ratio |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|:---:|---:|---:|---:|---:|\n");
  int n = 0, pass = 0;
  std::vector<double> ratios, sumD, sumZ;
  double totalD = 0.0, totalZ = 0.0;
  for (const Query& q : loadQueries()) {
    if (!only.empty() && q.label.find(only) == std::string::npos) continue;
    const CollisionWorld real(*q.scene);
    const Best best = bestClearance(q, real);
    // A* + B-spline, all defaults, through the OMPL wrapper.
    auto ss = makeSimpleSetup(q.scene);
    ss->setPlanner(PlannerRegistry::instance().create("wmrnav::Smoothed(wmrnav::AStar)",
                                                      ss->getSpaceInformation(), {}));
    const bool ok = ss->solve(kTimeLimit) == ob::PlannerStatus::EXACT_SOLUTION;
    PathMetrics sm;
    double exact = NAN, rawMin = NAN;
    if (ok) {
      const std::vector<Pose2> path = solutionPoses(*ss);
      sm = computePathMetrics(path, &real);
      exact = pathClearance(path, real, 10.0);
      // The raw A* path of the same defaults, for comparison.
      auto rs = makeSimpleSetup(q.scene);
      rs->setPlanner(std::make_shared<AStar>(rs->getSpaceInformation()));
      if (rs->solve(kTimeLimit) == ob::PlannerStatus::EXACT_SOLUTION)
        rawMin = computePathMetrics(solutionPoses(*rs), &real).minClearance;
    }
    // The smoother without keep_clearance (as before issue 12) on the same A* path.
    double offMin = NAN;
    {
      auto os = makeSimpleSetup(q.scene);
      os->setPlanner(PlannerRegistry::instance().create("wmrnav::Smoothed(wmrnav::AStar)",
                                                        os->getSpaceInformation(),
                                                        {{"bspline_keep_clearance", "0"}}));
      if (os->solve(kTimeLimit) == ob::PlannerStatus::EXACT_SOLUTION)
        offMin = computePathMetrics(solutionPoses(*os), &real).minClearance;
    }
    std::vector<double> td, tz;
    for (int i = 0; i < runs; ++i) {
      td.push_back(timeAStar(q, false).ms);
      tz.push_back(timeAStar(q, true).ms);
    }
    const double md = median(td), mz = median(tz);
    totalD += md;
    totalZ += mz;
    ratios.push_back(md / mz);
    const bool passed = ok && sm.minClearance >= 0.5 * best.value;
    ++n;
    pass += passed;
    char infeasible[32] = "–";
    if (best.value < kCap) std::snprintf(infeasible, sizeof infeasible, "%.3f", best.infeasible);
    std::printf(
        "| %s | %.3f | %s | %.3f | %.3f | %.3f | %.3f | %.2f | %s | %.3f | %.1f | %.1f | %.2f |\n",
        q.label.c_str(), best.value, infeasible, rawMin, sm.minClearance, exact, sm.medianClearance,
        best.value > 0 ? sm.minClearance / best.value : NAN, passed ? "yes" : "NO", offMin, md, mz,
        md / mz);
    std::fflush(stdout);
  }
  std::printf("\nqueries %d, pass (smoothed min >= 0.5 x best): %d/%d\n", n, pass, n);
  std::printf(
      "planning time defaults / clearance_weight 0: median ratio %.2f, max %.2f, sum of medians "
      "%.1f / %.1f ms = %.2f (target <= 1.3)\n",
      median(ratios), ratios.empty() ? NAN : *std::max_element(ratios.begin(), ratios.end()),
      totalD, totalZ, totalZ > 0 ? totalD / totalZ : NAN);
  std::printf("benchmark thread CPU %.1f s\n", bench::threadCpu() - tStart);
  return 0;
}
