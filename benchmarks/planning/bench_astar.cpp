// CellLatticeSearch on every scenario line of each shared MovingAI map (the fast path: plain
// bitmap, octile heuristic). One benchmark per map; an iteration runs all of the map's lines.
// Counters: queries, expansions per iteration, expansions/s, mean time per query. A Dijkstra
// run of the same lines (heuristic zero) is the in-process baseline: "speedup" = its time / A*'s.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "BenchData.h"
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
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
