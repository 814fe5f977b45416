// Control-loop costs: one fuzzy inference (compiled evaluator vs fuzzylite, same process), one
// controller tick, and one full closed-loop run (~60 s simulated at 50 Hz, with and without
// collision checks).
#include <benchmark/benchmark.h>
#include <time.h>

#include <cmath>
#include <random>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/FuzzyliteEngine.h"
#include "wmrnav/control/Simulator.h"

namespace {

using namespace wmrnav;

std::vector<double> randomInputs(std::size_t n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u01(0, 1), u11(-1, 1);
  std::vector<double> v(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    v[3 * i] = u01(rng);
    v[3 * i + 1] = u11(rng);
    v[3 * i + 2] = u11(rng);
  }
  return v;
}

constexpr std::size_t kInputs = 4096;

// Thread CPU time [ns]: the ratio below must not depend on how busy the (shared) machine is.
double cpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

double fuzzyliteNsPerCall() {
  static const double ns = [] {
    FuzzyliteEngine f =
        FuzzyliteEngine::fromFllFile(FuzzyController::configPath("fuzzy/path_tracker.fll"));
    const std::vector<double> in = randomInputs(kInputs);
    double out[2];
    const int n = 20000;
    const double t0 = cpuNs();
    for (int i = 0; i < n; ++i) {
      f.evaluate(&in[3 * (i % kInputs)], out);
      benchmark::DoNotOptimize(out);
    }
    return (cpuNs() - t0) / n;
  }();
  return ns;
}

void BM_FlcTick_Compiled(benchmark::State& state) {
  const auto engine = FuzzyController::defaultEngine();
  const std::vector<double> in = randomInputs(kInputs);
  double out[2];
  std::size_t i = 0;
  const double t0 = cpuNs();
  for (auto _ : state) {
    engine->evaluate(&in[3 * (i++ % kInputs)], out);
    benchmark::DoNotOptimize(out);
  }
  const double ns = (cpuNs() - t0) / static_cast<double>(state.iterations());
  state.counters["fuzzylite_cpu_ns"] = fuzzyliteNsPerCall();
  state.counters["speedup_vs_fuzzylite"] = fuzzyliteNsPerCall() / ns;
}
BENCHMARK(BM_FlcTick_Compiled);

void BM_FlcTick_Fuzzylite(benchmark::State& state) {
  FuzzyliteEngine f =
      FuzzyliteEngine::fromFllFile(FuzzyController::configPath("fuzzy/path_tracker.fll"));
  const std::vector<double> in = randomInputs(kInputs);
  double out[2];
  std::size_t i = 0;
  for (auto _ : state) {
    f.evaluate(&in[3 * (i++ % kInputs)], out);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_FlcTick_Fuzzylite);

// A 37 m path of straights and alternating left/right quarter turns (radius 2 m), sampled every 2
// cm, and boxes along both sides (0.45 m from the path centre line, robot half-width 0.2 m).
struct Course {
  ReferencePath path;
  Scene scene;
};

Course makeCourse() {
  std::vector<Pose2> p{Pose2(0, 0, 0)};
  auto line = [&](double len) {
    const Pose2 a = p.back();
    for (int i = 1; i <= static_cast<int>(len / 0.02); ++i)
      p.emplace_back(a.x + 0.02 * i * std::cos(a.yaw), a.y + 0.02 * i * std::sin(a.yaw), a.yaw);
  };
  auto arc = [&](double k, double len) {
    const Pose2 a = p.back();
    for (int i = 1; i <= static_cast<int>(len / 0.02); ++i) {
      const double s = 0.02 * i, th = a.yaw + k * s;
      p.emplace_back(a.x + (std::sin(th) - std::sin(a.yaw)) / k,
                     a.y - (std::cos(th) - std::cos(a.yaw)) / k, wrapAngle(th));
    }
  };
  for (int i = 0; i < 4; ++i) {
    line(2.0);
    arc(0.5, kPi);  // radius 2
    line(1.0);
    arc(-0.5, kPi);
  }
  Course c{ReferencePath(p), Scene()};
  c.scene.robot.footprint = Polygon::rectangle(0.5, 0.4);
  Bounds b;
  for (const Pose2& q : p) {
    b.xmin = std::min(b.xmin, q.x - 3.0);
    b.xmax = std::max(b.xmax, q.x + 3.0);
    b.ymin = std::min(b.ymin, q.y - 3.0);
    b.ymax = std::max(b.ymax, q.y + 3.0);
  }
  c.scene.bounds = b;
  for (double s = 1.0; s < c.path.length(); s += 1.5) {
    const Pose2 q = c.path.sample(s);
    for (double side : {-1.0, 1.0}) {
      const double ox = q.x - side * 0.6 * std::sin(q.yaw), oy = q.y + side * 0.6 * std::cos(q.yaw);
      Polygon box = Polygon::rectangle(0.3, 0.3, ox, oy);
      // Keep only boxes clear of every part of the path (the course crosses itself nowhere,
      // but neighbouring loops come close).
      if (c.path.project(Eigen::Vector2d(ox, oy)).distance >= 0.55)
        c.scene.obstacles.push_back(box);
    }
  }
  return c;
}

const Course& course() {
  static const Course c = makeCourse();
  return c;
}

void BM_FuzzyControllerTick(benchmark::State& state) {
  FuzzyController c(RobotDescription(), FuzzyController::defaultEngine());
  const Course& k = course();
  c.setPath(k.path);
  Pose2 pose(0.0, 0.05, 0.02);
  double t = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.computeCommand(pose, t));
    t += 0.02;
  }
}
BENCHMARK(BM_FuzzyControllerTick);

void simRun(benchmark::State& state, const std::string& name, bool withWorld) {
  const Course& k = course();
  const CollisionWorld world(k.scene);
  auto ctrl = makeController(name, k.scene.robot);
  SimOptions o;
  o.timeout = 200.0;
  TrackingMetrics m;
  for (auto _ : state) {
    m = withWorld ? simulate(world, k.path, *ctrl, o) : simulate(k.path, *ctrl, o);
    benchmark::DoNotOptimize(m);
  }
  state.counters["sim_s"] = m.steps * 0.02;
  state.counters["steps"] = m.steps;
  state.counters["success"] = m.success;
  state.counters["obstacles"] = static_cast<double>(k.scene.obstacles.size());
  state.counters["rms_ct_mm"] = 1000.0 * m.rmsCrossTrack;
}

void BM_SimulateRun_Fuzzy_Collision(benchmark::State& s) { simRun(s, "fuzzy", true); }
void BM_SimulateRun_Fuzzy_Free(benchmark::State& s) { simRun(s, "fuzzy", false); }
void BM_SimulateRun_PurePursuit_Collision(benchmark::State& s) { simRun(s, "pure_pursuit", true); }
void BM_SimulateRun_Kanayama_Collision(benchmark::State& s) { simRun(s, "kanayama", true); }
BENCHMARK(BM_SimulateRun_Fuzzy_Collision)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateRun_Fuzzy_Free)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateRun_PurePursuit_Collision)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateRun_Kanayama_Collision)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
