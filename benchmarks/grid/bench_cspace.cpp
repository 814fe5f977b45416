// HeadingCSpace on the maps of issue 11's speed targets: build() time (baseline: the
// ConfigurationGrid the A* fast path builds today, same map and lattice, same process), and
// lookups of poses / moves / turns at random (cell, heading) states (baseline: the exact
// CollisionWorld check of the same pose or motion, which is what every query costs without the
// layers). Counters: build_ms (CPU), uncertain fractions, exact checks per query, and the
// speed-up of a cold query batch over the raw exact checks.
#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "BenchData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/grid/ConfigurationGrid.h"
#include "wmrnav/grid/HeadingCSpace.h"
#include "wmrnav/scene/SceneLoader.h"

namespace wmrnav {
namespace {

struct Case {
  const char* name;
  const char* map;        // under the data dir
  const char* footprint;  // under the data dir; "" = 0.30 x 0.30 m square
  double resolution;
  int headings;
};

const Case kCases[] = {
    {"ros_warehouse", "ros/warehouse.yaml", "", 0.05, 16},
    {"parking1", "polygon/parking1.svg", "polygon/car.svg", 0.1, 32},
    {"warehouse", "polygon/warehouse.svg", "polygon/warehouse_robot.svg", 0.1, 32},
    {"warehouse2", "polygon/warehouse2.svg", "polygon/warehouse_robot.svg", 0.1, 16},
};

struct Loaded {
  Scene scene;
  std::shared_ptr<const CollisionWorld> world;
  Lattice lattice;
};

const Loaded* load(const Case& c) {
  static std::vector<std::unique_ptr<Loaded>> cache(std::size(kCases));
  const std::size_t i = static_cast<std::size_t>(&c - kCases);
  if (!cache[i]) {
    const auto path = bench::dataDir() / c.map;
    if (!std::filesystem::exists(path)) return nullptr;
    auto l = std::make_unique<Loaded>();
    l->scene = loadScene(path.string());
    if (*c.footprint)
      l->scene.robot.footprint = loadFootprint((bench::dataDir() / c.footprint).string());
    else
      l->scene.robot.footprint = Polygon::rectangle(0.30, 0.30);
    l->world = std::make_shared<const CollisionWorld>(l->scene);
    l->lattice = Lattice::over(l->scene.bounds, c.resolution);
    cache[i] = std::move(l);
  }
  return cache[i].get();
}

HeadingCSpace::Options options(int k) {
  HeadingCSpace::Options o;
  o.rasterSubdivision = k;
  return o;
}

double cpuNow() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

void BM_Build(benchmark::State& state, const Case* c) {
  const Loaded* l = load(*c);
  if (!l) return state.SkipWithError("shared data not found (WMRNAV_DATA_DIR)");
  const int k = static_cast<int>(state.range(0));
  double sec = 0.0, ctor = 0.0;
  std::size_t bytes = 0;
  int used = 0;
  for (auto _ : state) {
    const double t0 = cpuNow();
    HeadingCSpace cs(l->scene, l->world, l->lattice, c->headings, options(k));
    ctor += cpuNow() - t0;
    cs.build();
    sec += cs.buildSeconds();
    bytes = cs.memoryBytes();
    used = cs.rasterSubdivision();
    benchmark::DoNotOptimize(cs);
  }
  state.counters["build_ms"] = 1e3 * sec / state.iterations();
  state.counters["MiB"] = bytes / 1048576.0;
  state.counters["cells"] = double(l->lattice.cellCount());
  state.counters["k"] = used;
  state.counters["ctor_ms"] = 1e3 * ctor / state.iterations();
}

void BM_ConfigurationGridBaseline(benchmark::State& state, const Case* c) {
  const Loaded* l = load(*c);
  if (!l) return state.SkipWithError("shared data not found (WMRNAV_DATA_DIR)");
  for (auto _ : state) {
    ConfigurationGrid g(l->scene, l->world, l->lattice);
    benchmark::DoNotOptimize(g);
  }
}

struct Query {
  int x, y, h, kind;  // kind 0 pose, 1 move, 2 turn
};

/// A search-like workload: every pose, move and turn of every heading in 16 x 16-cell windows
/// around 24 random cells (A* touches the lattice in such dense local patches, not uniformly).
std::vector<Query> queries(const Lattice& lat, int headings) {
  std::mt19937_64 rng(42);
  std::vector<Query> q;
  for (int s = 0; s < 24; ++s) {
    const int cx = int(rng() % lat.width), cy = int(rng() % lat.height);
    for (int y = std::max(0, cy - 8); y < std::min(lat.height, cy + 8); ++y)
      for (int x = std::max(0, cx - 8); x < std::min(lat.width, cx + 8); ++x)
        for (int h = 0; h < headings; ++h)
          for (int kind = 0; kind < 3; ++kind) q.push_back({x, y, h, kind});
  }
  return q;
}

/// The workload above on a freshly built space (cold: layers computed on first
/// touch, exact checks run) and once more (warm: cached). The baseline is the exact
/// CollisionWorld check of 2,000 of the same queries (random sample), scaled.
void BM_Queries(benchmark::State& state, const Case* c) {
  const Loaded* l = load(*c);
  if (!l) return state.SkipWithError("shared data not found (WMRNAV_DATA_DIR)");
  const int k = static_cast<int>(state.range(0));
  const std::vector<Query> qs = queries(l->lattice, c->headings);
  std::vector<std::size_t> sample(2000);
  {
    std::mt19937_64 rng(7);
    for (auto& i : sample) i = rng() % qs.size();
  }
  const HeadingSet hs(c->headings);
  auto pose = [&](int x, int y, int h) {
    const Eigen::Vector2d p = l->lattice.centre(x, y);
    return Pose2(p.x(), p.y(), hs.yaw(h));
  };
  double cold = 0.0, warm = 0.0, exactBase = 0.0, layers = 0.0;
  std::uint64_t checks = 0;
  long uncertain = 0, total = 0;
  int used = 0;
  for (auto _ : state) {
    state.PauseTiming();
    HeadingCSpace cs(l->scene, l->world, l->lattice, c->headings, options(k));
    cs.build();
    state.ResumeTiming();
    const double t0 = cpuNow();
    long free = 0;
    for (const Query& q : qs)
      free += q.kind == 0   ? cs.poseFree(q.x, q.y, q.h)
              : q.kind == 1 ? cs.moveFree(q.x, q.y, q.h)
                            : cs.turnFree(q.x, q.y, q.h);
    const double t1 = cpuNow();
    for (const Query& q : qs)
      free += q.kind == 0   ? cs.poseFree(q.x, q.y, q.h)
              : q.kind == 1 ? cs.moveFree(q.x, q.y, q.h)
                            : cs.turnFree(q.x, q.y, q.h);
    const double t2 = cpuNow();
    benchmark::DoNotOptimize(free);
    cold += t1 - t0;
    warm += t2 - t1;
    checks += cs.exactChecks();
    state.PauseTiming();
    // Layers alone (no exact check) on another fresh space: what the lookups cost without FCL.
    HeadingCSpace fresh(l->scene, l->world, l->lattice, c->headings, options(k));
    fresh.build();
    used = fresh.rasterSubdivision();
    const double l0 = cpuNow();
    for (const Query& q : qs) {
      const auto cl = q.kind == 0   ? fresh.poseClass(q.x, q.y, q.h)
                      : q.kind == 1 ? fresh.moveClass(q.x, q.y, q.h)
                                    : fresh.turnClass(q.x, q.y, q.h);
      uncertain += cl == HeadingCSpace::Class::Uncertain;
      ++total;
    }
    layers += cpuNow() - l0;
    // Baseline: the exact check of 2,000 of the same queries, no layers.
    const double b0 = cpuNow();
    long hits = 0;
    for (std::size_t i : sample) {
      const Query& q = qs[i];
      const Pose2 a = pose(q.x, q.y, q.h);
      if (q.kind == 0)
        hits += l->world->inCollision(a);
      else if (q.kind == 1)
        hits += l->world->motionInCollision(a, pose(q.x + hs.dx(q.h), q.y + hs.dy(q.h), q.h));
      else
        hits += l->world->motionInCollision(a, pose(q.x, q.y, hs.next(q.h)));
    }
    benchmark::DoNotOptimize(hits);
    exactBase += (cpuNow() - b0) * (double(qs.size()) / 2000.0);
    state.ResumeTiming();
  }
  const double n = double(state.iterations()) * qs.size();
  state.counters["cold_ns_per_query"] = 1e9 * cold / n;
  state.counters["warm_ns_per_query"] = 1e9 * warm / n;
  state.counters["layer_ns_per_query"] = 1e9 * layers / n;
  state.counters["exact_us_per_check"] = checks ? 1e6 * (cold - layers) / double(checks) : 0.0;
  state.counters["exact_ns_per_query"] = 1e9 * exactBase / n;
  state.counters["speedup_cold"] = exactBase / cold;
  state.counters["exact_checks_per_query"] = double(checks) / n;
  state.counters["uncertain_fraction"] = double(uncertain) / double(total);
  state.counters["k"] = used;
}

int registerAll() {
  for (const Case& c : kCases) {
    for (int k : {0, 1, 2})
      benchmark::RegisterBenchmark((std::string("build/") + c.name).c_str(), BM_Build, &c)
          ->Arg(k)
          ->Unit(benchmark::kMillisecond)
          ->MinTime(0.3);
    benchmark::RegisterBenchmark((std::string("configuration_grid/") + c.name).c_str(),
                                 BM_ConfigurationGridBaseline, &c)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
    for (int k : {0, 1, 2})
      benchmark::RegisterBenchmark((std::string("queries/") + c.name).c_str(), BM_Queries, &c)
          ->Arg(k)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(2);
  }
  return 0;
}
const int registered = registerAll();

}  // namespace
}  // namespace wmrnav

BENCHMARK_MAIN();
