// wmrnav movingai MAP SCEN: runs every scenario line through CellLatticeSearch (point robot at cell
// centres, sqrt(2) diagonals, no corner cutting) and compares with the stored optimum.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "Command.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/JsonWriter.h"
#include "wmrnav/grid/GridBitmap.h"
#include "wmrnav/planning/CellLatticeSearch.h"
#include "wmrnav/scene/MovingAi.h"

namespace wmrnav::cli {
namespace {

struct Options {
  std::string map, scen, json, heuristic = "octile";
  bool quiet = false;
};

int run(const Options& o) {
  checkOutputPath("--json", o.json, {o.map, o.scen});
  const OccupancyGrid grid = loadMovingAiMap(o.map);
  const auto queries = loadMovingAiScenarios(o.scen);
  for (const auto& q : queries)
    if (q.mapWidth != grid.width() || q.mapHeight != grid.height())
      throw ParseError(o.scen, q.line,
                       "scenario is for a " + std::to_string(q.mapWidth) + " x " +
                           std::to_string(q.mapHeight) + " map, " + o.map + " is " +
                           std::to_string(grid.width()) + " x " + std::to_string(grid.height()));
  CellLatticeSearch astar(grid.width(), grid.height(), blockedBitmap(grid));
  SearchParams p;
  p.heuristic = parseGridHeuristic(o.heuristic);
  struct Row {
    int line;
    double length, optimal, time;
    std::uint64_t expansions;
    bool ok;
  };
  std::vector<Row> rows;
  rows.reserve(queries.size());
  double total = 0.0;
  std::uint64_t totalExp = 0;
  int bad = 0;
  if (!o.quiet)
    std::printf("%6s %12s %12s %10s %10s %10s\n", "line", "length", "optimal", "|diff|",
                "expansions", "time_ms");
  for (const auto& q : queries) {
    const auto t0 = std::chrono::steady_clock::now();
    const CellSearchResult r = astar.search({q.startX, q.startY}, {q.goalX, q.goalY}, p);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double len = r.found() ? r.cost : -1.0;  // -1: unreachable (or endpoint blocked)
    const double diff = r.found() ? std::abs(len - q.optimalLength) : INFINITY;
    const bool ok = diff <= 1e-4 * std::max(1.0, q.optimalLength);
    bad += !ok;
    total += dt;
    totalExp += r.expansions;
    rows.push_back({q.line, len, q.optimalLength, dt, r.expansions, ok});
    if (!o.quiet || !ok)
      std::printf("%6d %12.6f %12.6f %10.3g %10llu %10.4f%s\n", q.line, len, q.optimalLength, diff,
                  static_cast<unsigned long long>(r.expansions), dt * 1e3,
                  ok ? "" : (r.found() ? "  MISMATCH" : "  NOT FOUND"));
  }
  std::printf("total: %zu queries, %d mismatches, %llu expansions, %.4f s search time",
              queries.size(), bad, static_cast<unsigned long long>(totalExp), total);
  if (total > 0) std::printf(", %.2f M expansions/s", totalExp / total / 1e6);
  std::printf("\n");
  if (!o.json.empty()) {
    AtomicOutputFile out(o.json);
    JsonWriter w(out.stream(), 0);
    w.beginObject().field("map", o.map).field("scen", o.scen).key("queries").beginArray();
    for (const Row& row : rows)
      w.beginObject()
          .field("line", row.line)
          .field("length", row.length)
          .field("optimal", row.optimal)
          .field("expansions", row.expansions)
          .field("time_s", row.time)
          .endObject();
    w.endArray().field("total_time_s", total).field("total_expansions", totalExp).endObject();
    out.stream() << "\n";
    out.commit();
  }
  return bad ? 1 : 0;
}

}  // namespace
}  // namespace wmrnav::cli

WMRNAV_COMMAND("movingai",
               "Run every MovingAI scenario line with A* and compare with the stored optimum "
               "(exit 1 on any mismatch)",
               [](CLI::App& sub) -> std::function<int()> {
                 auto o = std::make_shared<wmrnav::cli::Options>();
                 sub.add_option("MAP", o->map, "MovingAI .map file")->required();
                 sub.add_option("SCEN", o->scen, "its .scen file")->required();
                 sub.add_option("--json", o->json, "write per-query results as JSON");
                 sub.add_option("--heuristic", o->heuristic,
                                "octile (default), euclidean, manhattan or zero")
                     ->check(CLI::IsMember({"octile", "euclidean", "manhattan", "zero"}));
                 sub.add_flag("--quiet,-q", o->quiet, "print only mismatches and the total");
                 return [o] { return wmrnav::cli::run(*o); };
               });
