// CollisionWorld query cost on a polygon map (warehouse.svg + warehouse_robot.svg, 88 convex
// obstacles) and a ROS grid map (ros/warehouse.yaml, 0.5 x 0.4 m rectangle robot).
//
// Baselines, measured on the same poses in this process and reported as counters:
// * linear_sat_ns: Bench-MR's method, a separating-axis test of the footprint against every
//   obstacle in a linear scan (polygon map only).
// * naive_fcl_ns: textbook FCL use, the same broad phase with fcl::collide and a default
//   CollisionRequest (libccd GJK) on a freshly built query object per call.
// speedup_* = baseline time / CollisionWorld time.
#include <benchmark/benchmark.h>
#include <fcl/fcl.h>
#include <time.h>

#include <memory>
#include <random>

#include "BenchData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/scene/SceneLoader.h"

namespace {

using namespace wmrnav;
using Vec2 = Eigen::Vector2d;

// Thread CPU time: the machine is shared, so wall time would mostly measure other processes.
double cpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

struct Fixture {
  Scene scene;
  std::unique_ptr<CollisionWorld> world;
  std::vector<Pose2> valid;                           // random valid poses
  std::vector<std::pair<Pose2, Pose2>> motions;       // short motions between valid poses
  std::vector<std::pair<Pose2, Pose2>> translations;  // straight drives along the yaw
  std::size_t translationCollisions = 0;
  int motionCollisions = 0;
};

Fixture build(Scene scene, double motionLength, std::uint64_t seed) {
  Fixture f;
  f.scene = std::move(scene);
  f.world = std::make_unique<CollisionWorld>(f.scene);
  const Bounds& b = f.scene.bounds;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(b.xmin, b.xmax), uy(b.ymin, b.ymax), ut(-kPi, kPi);
  while (f.valid.size() < 4096) {
    const Pose2 p(ux(rng), uy(rng), ut(rng));
    if (f.world->isValid(p)) f.valid.push_back(p);
  }
  std::uniform_real_distribution<double> dyaw(-0.5, 0.5);
  for (std::size_t i = 0; f.motions.size() < 1024; ++i) {
    const Pose2& a = f.valid[i % f.valid.size()];
    const double dir = ut(rng);
    const Pose2 c(a.x + motionLength * std::cos(dir), a.y + motionLength * std::sin(dir),
                  wrapAngle(a.yaw + dyaw(rng)));
    if (!f.world->isValid(c)) continue;
    f.motions.emplace_back(a, c);
    f.motionCollisions += f.world->motionInCollision(a, c);
  }
  // Drives along the heading (what A*'s moves and the smoother's shortcuts are), free or not.
  for (std::size_t i = 0; f.translations.size() < 1024; ++i) {
    const Pose2& a = f.valid[i % f.valid.size()];
    const Pose2 c(a.x + motionLength * std::cos(a.yaw), a.y + motionLength * std::sin(a.yaw),
                  a.yaw);
    if (!f.world->isValid(c)) continue;
    f.translations.emplace_back(a, c);
    f.translationCollisions += f.world->motionInCollision(a, c);
  }
  return f;
}

Fixture& warehouse() {
  static Fixture f = [] {
    Scene s = loadScene((bench::dataDir() / "polygon/warehouse.svg").string());
    s.robot.footprint = loadFootprint((bench::dataDir() / "polygon/warehouse_robot.svg").string());
    return build(std::move(s), 1.0, 1);
  }();
  return f;
}

Fixture& rosWarehouse() {
  static Fixture f = [] {
    Scene s = loadScene((bench::dataDir() / "ros/warehouse.yaml").string());
    s.robot.footprint = Polygon::rectangle(0.5, 0.4);
    return build(std::move(s), 0.25, 2);
  }();
  return f;
}

// ---- baselines ------------------------------------------------------------------------------

bool satOverlap(const std::vector<Vec2>& A, const std::vector<Vec2>& B) {
  auto separated = [](const std::vector<Vec2>& X, const std::vector<Vec2>& Y) {
    for (std::size_t i = 0; i < X.size(); ++i) {
      const Vec2 e = X[(i + 1) % X.size()] - X[i];
      const Vec2 n(e.y(), -e.x());
      double lo = std::numeric_limits<double>::infinity();
      for (const auto& y : Y) lo = std::min(lo, n.dot(y - X[i]));
      if (lo > 0) return true;
    }
    return false;
  };
  return !separated(A, B) && !separated(B, A);
}

double linearSatNs(const Fixture& f) {
  std::vector<std::vector<Vec2>> obs;
  for (const auto& o : f.scene.obstacles) obs.push_back(o.vertices());
  std::vector<Vec2> fp;
  int hits = 0;
  const int n = 20000;
  const double t0 = cpuNs();
  for (int i = 0; i < n; ++i) {
    const Pose2& p = f.valid[static_cast<std::size_t>(i) % f.valid.size()];
    fp.clear();
    for (const auto& v : f.world->footprint().vertices()) fp.push_back(p.transform(v));
    for (const auto& o : obs)
      if (satOverlap(fp, o)) {
        ++hits;
        break;
      }
  }
  const double t1 = cpuNs();
  benchmark::DoNotOptimize(hits);
  return (t1 - t0) / n;
}

std::shared_ptr<fcl::CollisionGeometryd> flatConvex(const std::vector<Vec2>& v) {
  auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const auto& p : v) verts->emplace_back(p.x(), p.y(), 0.0);
  auto faces = std::make_shared<std::vector<int>>();
  const int n = static_cast<int>(v.size());
  faces->push_back(n);
  for (int i = 0; i < n; ++i) faces->push_back(i);
  faces->push_back(n);
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  return std::make_shared<fcl::Convexd>(verts, 2, faces);
}

double naiveFclNs(const Fixture& f) {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objs;
  std::vector<fcl::CollisionObjectd*> raw;
  for (const auto& o : f.scene.obstacles) {
    objs.push_back(std::make_unique<fcl::CollisionObjectd>(flatConvex(o.vertices())));
    raw.push_back(objs.back().get());
  }
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObjects(raw);
  manager.setup();
  const auto fpGeom = flatConvex(f.world->footprint().vertices());
  int hits = 0;
  const int n = 5000;
  const double t0 = cpuNs();
  for (int i = 0; i < n; ++i) {
    const Pose2& p = f.valid[static_cast<std::size_t>(i) % f.valid.size()];
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = Eigen::AngleAxisd(p.yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
    tf.translation() = fcl::Vector3d(p.x, p.y, 0);
    fcl::CollisionObjectd query(fpGeom, tf);
    fcl::DefaultCollisionData<double> data;
    manager.collide(&query, &data, fcl::DefaultCollisionFunction);
    hits += data.result.isCollision();
  }
  const double t1 = cpuNs();
  benchmark::DoNotOptimize(hits);
  return (t1 - t0) / n;
}

// ---- benchmarks -----------------------------------------------------------------------------

void BM_InCollision(benchmark::State& st, Fixture& (*get)(), bool baselines) {
  Fixture& f = get();
  std::size_t i = 0;
  const double t0 = cpuNs();
  for (auto _ : st) benchmark::DoNotOptimize(f.world->inCollision(f.valid[i++ % f.valid.size()]));
  const double t1 = cpuNs();
  const double ns = (t1 - t0) / static_cast<double>(st.iterations());
  if (baselines) {
    const double sat = linearSatNs(f), naive = naiveFclNs(f);
    st.counters["linear_sat_ns"] = sat;
    st.counters["naive_fcl_ns"] = naive;
    st.counters["speedup_vs_linear_sat"] = sat / ns;
    st.counters["speedup_vs_naive_fcl"] = naive / ns;
  }
  st.counters["shapes"] = static_cast<double>(f.world->obstacleShapeCount());
}

void BM_Clearance(benchmark::State& st, Fixture& (*get)(), double bound) {
  Fixture& f = get();
  std::size_t i = 0;
  for (auto _ : st)
    benchmark::DoNotOptimize(f.world->clearance(f.valid[i++ % f.valid.size()], bound));
}

void BM_Motion(benchmark::State& st, Fixture& (*get)()) {
  Fixture& f = get();
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& m = f.motions[i++ % f.motions.size()];
    benchmark::DoNotOptimize(f.world->motionInCollision(m.first, m.second));
  }
  st.counters["colliding_fraction"] =
      static_cast<double>(f.motionCollisions) / static_cast<double>(f.motions.size());
}

// Straight drives: one exact swept-hull query each. Baseline (same drives with a 1e-9 rad turn,
// so that motionInCollision takes conservative advancement, its general method).
void BM_Translation(benchmark::State& st, Fixture& (*get)(), bool advancement) {
  Fixture& f = get();
  std::size_t i = 0;
  for (auto _ : st) {
    const auto& m = f.translations[i++ % f.translations.size()];
    Pose2 b = m.second;
    if (advancement) b.yaw = m.first.yaw + 1e-9;
    benchmark::DoNotOptimize(f.world->motionInCollision(m.first, b));
  }
  st.counters["colliding_fraction"] =
      static_cast<double>(f.translationCollisions) / static_cast<double>(f.translations.size());
}

constexpr double kInf = std::numeric_limits<double>::infinity();

BENCHMARK_CAPTURE(BM_InCollision, warehouse_svg, warehouse, true);
BENCHMARK_CAPTURE(BM_Clearance, warehouse_svg, warehouse, kInf);
BENCHMARK_CAPTURE(BM_Clearance, warehouse_svg_bound_1m, warehouse, 1.0);
BENCHMARK_CAPTURE(BM_Motion, warehouse_svg_1m, warehouse);
BENCHMARK_CAPTURE(BM_Translation, warehouse_svg_1m_hull, warehouse, false);
BENCHMARK_CAPTURE(BM_Translation, warehouse_svg_1m_advancement_baseline, warehouse, true);
BENCHMARK_CAPTURE(BM_InCollision, ros_warehouse, rosWarehouse, false);
BENCHMARK_CAPTURE(BM_Clearance, ros_warehouse, rosWarehouse, kInf);
BENCHMARK_CAPTURE(BM_Clearance, ros_warehouse_bound_0_5m, rosWarehouse, 0.5);
BENCHMARK_CAPTURE(BM_Motion, ros_warehouse_0_25m, rosWarehouse);
BENCHMARK_CAPTURE(BM_Translation, ros_warehouse_0_25m_hull, rosWarehouse, false);
BENCHMARK_CAPTURE(BM_Translation, ros_warehouse_0_25m_advancement_baseline, rosWarehouse, true);

}  // namespace

BENCHMARK_MAIN();
