// B-spline smoothing + full footprint verification of a ~100 m warehouse path
// (shared/maps/polygon/warehouse.svg, warehouse_robot.svg). The raw path is a hand-picked
// collision-free polyline down the west aisle, along the south corridor and up the second
// aisle (checked valid before timing), once as 4 vertices and once as an A*-like chain of
// vertices every 0.5 m. Baseline in the same process: checking the smoother's own dense output
// pose by pose with CollisionWorld::motionInCollision (the straightforward alternative to the
// smoother's built-in continuous verification).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "BenchData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/smoothing/BSplineSmoother.h"

namespace {

using namespace wmrnav;

struct Fixture {
  Scene scene;
  std::unique_ptr<CollisionWorld> world;
  std::vector<Pose2> corners, dense;
};

const Fixture* fixture() {
  static const Fixture* f = [] {
    auto* x = new Fixture;
    const auto dir = bench::dataDir() / "polygon";
    if (!std::filesystem::exists(dir / "warehouse.svg")) return static_cast<Fixture*>(nullptr);
    x->scene = loadScene((dir / "warehouse.svg").string());
    x->scene.robot.footprint = loadFootprint((dir / "warehouse_robot.svg").string());
    x->world = std::make_unique<CollisionWorld>(x->scene);
    // Bench-MR's warehouse start (7.5, -10, -1.58) heading south; goal facing north.
    x->corners = {{7.5, -10, -kPi / 2}, {8.0, -66, -kPi / 2}, {25.8, -66, 0}, {25.8, -40, kPi / 2}};
    for (std::size_t i = 0; i + 1 < x->corners.size(); ++i) {
      const Pose2 &a = x->corners[i], &b = x->corners[i + 1];
      const double h = std::atan2(b.y - a.y, b.x - a.x);
      const int n = static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 0.5));
      for (int j = 0; j < n; ++j) {
        Pose2 p = interpolate(a, b, double(j) / n);
        p.yaw = j == 0 && i == 0 ? a.yaw : h;
        x->dense.push_back(p);
      }
      // The input is valid: straight translations along each leg, turns on the spot.
      Pose2 a2 = a, b2 = b;
      a2.yaw = b2.yaw = h;
      if (x->world->motionInCollision(a2, b2) || x->world->motionInCollision(a, a2) ||
          x->world->motionInCollision(b2, b))
        throw std::runtime_error("bench_smoothing: raw warehouse path collides");
    }
    x->dense.push_back(x->corners.back());
    return x;
  }();
  return f;
}

void run(benchmark::State& state, bool densePath, int order) {
  const Fixture* f = fixture();
  if (!f) {
    state.SkipWithError("shared maps not found (set WMRNAV_DATA_DIR)");
    return;
  }
  BSplineSmootherOptions o;
  o.order = order;
  const BSplineSmoother smoother(o);
  const auto& raw = densePath ? f->dense : f->corners;
  SmoothingResult r;
  for (auto _ : state) {
    r = smoother.smooth(raw, *f->world);
    benchmark::DoNotOptimize(r.path.data());
  }
  if (!r.valid || r.fallbackStretches) state.SkipWithError("unexpected smoothing result");
  state.counters["raw_vertices"] = static_cast<double>(raw.size());
  state.counters["length_m"] = r.length;
  state.counters["poses"] = static_cast<double>(r.path.size());
  state.counters["queries"] = static_cast<double>(r.clearanceQueries);
  state.counters["repairs"] = r.repairs;
  state.counters["max_kappa"] = r.maxCurvature;
}

void BM_Smooth_Corners_k3(benchmark::State& s) { run(s, false, 3); }
void BM_Smooth_Corners_k4(benchmark::State& s) { run(s, false, 4); }
void BM_Smooth_AStarLike_k3(benchmark::State& s) { run(s, true, 3); }
void BM_Smooth_AStarLike_k4(benchmark::State& s) { run(s, true, 4); }

// Baseline: verify the smoothed dense path pose-to-pose with motionInCollision.
void BM_Baseline_DenseMotionCheck(benchmark::State& state) {
  const Fixture* f = fixture();
  if (!f) {
    state.SkipWithError("shared maps not found (set WMRNAV_DATA_DIR)");
    return;
  }
  const SmoothingResult r = BSplineSmoother().smooth(f->corners, *f->world);
  bool any = false;
  for (auto _ : state) {
    any = false;
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
      any = any || f->world->motionInCollision(r.path[i], r.path[i + 1]);
    benchmark::DoNotOptimize(any);
  }
  if (any) state.SkipWithError("smoothed path collides under motionInCollision");
  state.counters["poses"] = static_cast<double>(r.path.size());
}

#define WMRNAV_BENCH(fn) \
  BENCHMARK(fn)->Unit(benchmark::kMillisecond)->Repetitions(15)->ReportAggregatesOnly(true)
WMRNAV_BENCH(BM_Smooth_Corners_k3);
WMRNAV_BENCH(BM_Smooth_Corners_k4);
WMRNAV_BENCH(BM_Smooth_AStarLike_k3);
WMRNAV_BENCH(BM_Smooth_AStarLike_k4);
WMRNAV_BENCH(BM_Baseline_DenseMotionCheck);

}  // namespace

BENCHMARK_MAIN();
