// wmrnav::AStar on the Bench-MR polygon queries (parking1-3, warehouse, warehouse2): one solve
// per query, printing status, path length, backward moves, expansions and time.
//
//   bench_astar_heading [--lattice cell|heading] [--headings 8|16] [--resolution R]
//                       [--reverse 0|1] [--reverse-cost C] [--turn-cost C] [--time T]
//                       [--only SUBSTR] [--print 1]
//
// Defaults: heading lattice, 16 headings, 0.1 m, reverse on, 30 s per query, every query.
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

#include "BenchData.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/scene/BenchMrQueries.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
using namespace wmrnav;

namespace {

// PlannerStatus::asString() of OMPL 1.5.2 has no text for ABORT.
const char* statusName(ob::PlannerStatus s) {
  switch (ob::PlannerStatus::StatusType(s)) {
    case ob::PlannerStatus::EXACT_SOLUTION:
      return "EXACT";
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
      return "APPROXIMATE";
    case ob::PlannerStatus::TIMEOUT:
      return "TIMEOUT";
    case ob::PlannerStatus::ABORT:
      return "ABORT";
    case ob::PlannerStatus::INVALID_START:
      return "INVALID_START";
    case ob::PlannerStatus::INVALID_GOAL:
      return "INVALID_GOAL";
    case ob::PlannerStatus::CRASH:
      return "CRASH";
    default:
      return "OTHER";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string lattice = "heading", only, headings = "16", resolution = "0.1", reverse = "1",
              turnCost = "0", reverseCost = "1";
  bool print = false;
  double timeLimit = 30.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--lattice")
      lattice = v;
    else if (k == "--headings")
      headings = v;
    else if (k == "--resolution")
      resolution = v;
    else if (k == "--reverse")
      reverse = v;
    else if (k == "--turn-cost")
      turnCost = v;
    else if (k == "--reverse-cost")
      reverseCost = v;
    else if (k == "--print")
      print = v == "1";
    else if (k == "--time")
      timeLimit = std::atof(v.c_str());
    else if (k == "--only")
      only = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto poly = bench::dataDir() / "polygon";
  if (!std::filesystem::exists(poly / "car.svg")) {
    std::fprintf(stderr, "shared data not found under %s\n", poly.string().c_str());
    return 1;
  }
  std::printf(
      "lattice=%s headings=%s resolution=%s reverse=%s reverse_cost=%s turn_cost=%s time=%g s\n",
      lattice.c_str(), headings.c_str(), resolution.c_str(), reverse.c_str(), reverseCost.c_str(),
      turnCost.c_str(), timeLimit);
  std::printf(
      "| query | status | length [m] | straight [m] | backward segments | cusps | expansions | "
      "CPU ms |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& q : benchmr::polygonQueries()) {
    const std::string label = std::string(q.map) + "#" + std::to_string(q.index);
    if (!only.empty() && label.find(only) == std::string::npos) continue;
    auto scene =
        std::make_shared<Scene>(loadScene((poly / (std::string(q.map) + ".svg")).string()));
    scene->robot.footprint = loadFootprint((poly / benchmr::footprintFor(q.map)).string());
    scene->start = q.start;
    scene->goal = q.goal;
    auto ss = makeSimpleSetup(std::shared_ptr<const Scene>(scene));
    auto astar = std::make_shared<AStar>(ss->getSpaceInformation());
    auto& ps = astar->params();
    if (!ps.setParam("lattice", lattice) || !ps.setParam("headings", headings) ||
        !ps.setParam("resolution", resolution) || !ps.setParam("reverse", reverse) ||
        !ps.setParam("turn_cost", turnCost) || !ps.setParam("reverse_cost", reverseCost)) {
      std::fprintf(stderr, "bad parameter value\n");
      return 2;
    }
    ss->setPlanner(astar);
    timespec c0{}, c1{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    const ob::PlannerStatus st = ss->solve(timeLimit);
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    const double ms = 1e3 * (c1.tv_sec - c0.tv_sec) + 1e-6 * (c1.tv_nsec - c0.tv_nsec);
    const bool ok = st == ob::PlannerStatus::EXACT_SOLUTION;
    // Cusps: changes between forward and backward travel along the path.
    int cusps = 0;
    if (ok) {
      const auto& path = ss->getSolutionPath();
      int last = 0;
      for (std::size_t i = 1; i < path.getStateCount(); ++i) {
        const Pose2 a = stateToPose(*ss->getStateSpace(), path.getState(i - 1));
        const Pose2 b = stateToPose(*ss->getStateSpace(), path.getState(i));
        if (std::hypot(b.x - a.x, b.y - a.y) < 1e-12) continue;
        const int dir = std::cos(a.yaw) * (b.x - a.x) + std::sin(a.yaw) * (b.y - a.y) < 0 ? -1 : 1;
        if (last != 0 && dir != last) ++cusps;
        last = dir;
      }
    }
    std::printf("| %s | %s | %s | %.2f | %s | %s | %llu | %.0f |\n", label.c_str(), statusName(st),
                ok ? std::to_string(astar->lastPathLength()).substr(0, 6).c_str() : "-",
                std::hypot(q.goal.x - q.start.x, q.goal.y - q.start.y),
                ok ? std::to_string(astar->lastBackwardMoves()).c_str() : "-",
                ok ? std::to_string(cusps).c_str() : "-",
                static_cast<unsigned long long>(astar->expansions()), ms);
    if (print && ok) {
      // x y yaw, and "B" after a state reached by a backward move.
      const auto& path = ss->getSolutionPath();
      Pose2 prev;
      for (std::size_t i = 0; i < path.getStateCount(); ++i) {
        const Pose2 p = stateToPose(*ss->getStateSpace(), path.getState(i));
        const bool back =
            i > 0 &&
            std::cos(prev.yaw) * (p.x - prev.x) + std::sin(prev.yaw) * (p.y - prev.y) < -1e-12;
        std::printf("    %8.3f %8.3f %7.3f%s\n", p.x, p.y, p.yaw, back ? " B" : "");
        prev = p;
      }
    }
    std::fflush(stdout);
  }
  return 0;
}
