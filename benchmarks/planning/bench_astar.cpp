// CellLatticeSearch on every scenario line of each shared MovingAI map (the fast path: plain
// bitmap, octile heuristic). One benchmark per map; an iteration runs all of the map's lines.
// Counters: queries, expansions per iteration, expansions/s, mean time per query. A Dijkstra
// run of the same lines (heuristic zero) gives the heuristic's effect in the same process.
// vs_baseline/<map>: today's engine against the flat GridAStar it replaced (benchmark-only copy
// in baseline/, issue 11's "search speed no worse than today"), same scenario lines, same
// process, in ABBA order within every iteration so load drift and cache order hit both alike;
// counters new_ms and old_ms (thread CPU per pass over all lines) and new_over_old (< 1: the engine
// is faster). The two must find the same costs and expansions (checked: the benchmark fails
// otherwise).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "BenchData.h"
#include "baseline/GridAStar.h"
#include "wmrnav/grid/GridBitmap.h"
#include "wmrnav/planning/CellLatticeSearch.h"
#include "wmrnav/scene/MovingAi.h"

namespace fs = std::filesystem;
using namespace wmrnav;

namespace {

struct MapData {
  OccupancyGrid grid;
  std::vector<MovingAiQuery> queries;
};

void runAll(CellLatticeSearch& astar, const MapData& m, const SearchParams& p,
            std::uint64_t& expansions, double& cost) {
  for (const auto& q : m.queries) {
    const auto r = astar.search({q.startX, q.startY}, {q.goalX, q.goalY}, p);
    expansions += r.expansions;
    cost += r.cost;
  }
}

void BM_MovingAi(benchmark::State& state, std::string name, GridHeuristic heuristic) {
  const fs::path map = bench::dataDir() / "movingai" / (name + ".map");
  MapData m{loadMovingAiMap(map.string()), loadMovingAiScenarios(map.string() + ".scen")};
  CellLatticeSearch astar(m.grid.width(), m.grid.height(), blockedBitmap(m.grid));
  SearchParams p;
  p.heuristic = heuristic;
  std::uint64_t expansions = 0;
  double cost = 0.0;
  for (auto _ : state) {
    expansions = 0;
    runAll(astar, m, p, expansions, cost);
    benchmark::DoNotOptimize(cost);
  }
  const double n = static_cast<double>(m.queries.size());
  state.counters["queries"] = n;
  state.counters["expansions"] = static_cast<double>(expansions);
  state.counters["exp_per_s"] = benchmark::Counter(
      static_cast<double>(expansions) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["time_per_query"] = benchmark::Counter(
      n * state.iterations(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

double threadCpu() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

void BM_VsBaseline(benchmark::State& state, std::string name) {
  const fs::path map = bench::dataDir() / "movingai" / (name + ".map");
  MapData m{loadMovingAiMap(map.string()), loadMovingAiScenarios(map.string() + ".scen")};
  const std::vector<std::uint8_t> bits = blockedBitmap(m.grid);
  CellLatticeSearch engine(m.grid.width(), m.grid.height(), bits);
  baseline::GridAStar old(m.grid.width(), m.grid.height(), bits);
  const SearchParams p;                // octile, 8-connected
  const baseline::GridSearchParams q;  // the same defaults
  std::uint64_t expNew = 0, expOld = 0;
  double costNew = 0.0, costOld = 0.0;
  auto runOld = [&] {
    for (const auto& sq : m.queries) {
      const auto r = old.search({sq.startX, sq.startY}, {sq.goalX, sq.goalY}, q);
      expOld += r.expansions;
      costOld += r.cost;
    }
  };
  // One untimed pass of each first: the baseline writes its arrays in setMap(), the engine's
  // records are mapped on first touch; both are then warm, as for every later query on the map.
  runAll(engine, m, p, expNew, costNew);
  runOld();
  double tNew = 0.0, tOld = 0.0;
  for (auto _ : state) {
    expNew = expOld = 0;
    costNew = costOld = 0.0;
    // ABBA order (new, old, old, new) within every iteration: each side runs first once and
    // after the other once, so neither always gets the other's cache leftovers, even when a
    // repetition is a single iteration (large maps).
    for (int k = 0; k < 4; ++k) {
      const bool isNew = k == 0 || k == 3;
      const double t0 = threadCpu();
      if (isNew)
        runAll(engine, m, p, expNew, costNew);
      else
        runOld();
      (isNew ? tNew : tOld) += threadCpu() - t0;
    }
    benchmark::DoNotOptimize(costNew);
    benchmark::DoNotOptimize(costOld);
  }
  if (expNew != expOld || std::abs(costNew - costOld) > 1e-6 * std::max(1.0, costOld)) {
    state.SkipWithError("the engine and the baseline disagree (expansions or costs)");
    return;
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["queries"] = static_cast<double>(m.queries.size());
  state.counters["expansions"] = static_cast<double>(expNew) / 2.0;  // per pass over the lines
  state.counters["new_ms"] = 1e3 * tNew / (2.0 * it);
  state.counters["old_ms"] = 1e3 * tOld / (2.0 * it);
  state.counters["new_over_old"] = tNew / tOld;
  state.counters["new_Mexp_per_s"] = 1e-6 * double(expNew) * it / tNew;
  state.counters["old_Mexp_per_s"] = 1e-6 * double(expOld) * it / tOld;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path dir = bench::dataDir() / "movingai";
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".map" && fs::exists(e.path().string() + ".scen"))
      names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  if (names.empty()) std::cerr << "bench_astar: no MovingAI maps in " << dir << "\n";
  for (const auto& n : names) {
    benchmark::RegisterBenchmark(("astar/" + n).c_str(), BM_MovingAi, n, GridHeuristic::Octile)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.5);
    benchmark::RegisterBenchmark(("dijkstra/" + n).c_str(), BM_MovingAi, n, GridHeuristic::Zero)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.5);
    benchmark::RegisterBenchmark(("vs_baseline/" + n).c_str(), BM_VsBaseline, n)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.5);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
