// Private state of wmrnav::AStar shared by its sources (AStar.cpp, AStarCellLattice.cpp,
// AStarHeadingLattice.cpp). Not installed.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "wmrnav/grid/ClearanceCost.h"
#include "wmrnav/grid/Lattice.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/LatticeValidity.h"
#include "wmrnav/planning/CellLatticeSearch.h"
#include "wmrnav/planning/HeadingLatticeSearch.h"

namespace wmrnav {

// How far along the start's / goal's heading line connections reach [m] (heading lattice).
constexpr double kLineReach = 3.0;

struct AStar::Impl {
  /// A coarse level of the coarse-to-fine cell lattice (generic path, automatic resolution):
  /// solved first; the next finer level only when it has no path.
  struct CellLevel {
    Lattice lattice;
    std::unique_ptr<LatticeValidity> validity;  // per query (clear() drops it)
    CellLatticeSearch search;                   // its workspace is kept across queries
    bool ready = false;
  };

  bool se2 = false;
  bool fast = false;
  Lattice lattice;
  CellLatticeSearch search;
  HeadingLatticeSearch hsearch;
  // Map-derived data and validity caches; dropped by clear() (a new query starts cold).
  std::unique_ptr<LatticeValidity> validity;
  bool mapReady = false;          // validity prepared and the search map set for this setup
  double buildSeconds = 0.0;      // CPU time of the last map build (inside solve)
  std::vector<CellLevel> coarse;  // coarsest first; empty: the lattice alone
  // The clearance cost of this query on `lattice` (inactive when off), and whether the last
  // search ended with OPEN exhausted (the floor's fallback).
  ClearanceCost clearance;
  bool exhausted = false;
  // The lattice and search of the last cell-lattice solve (planner data).
  const Lattice* solvedLattice = nullptr;
  const CellLatticeSearch* solvedSearch = nullptr;
  double solvedResolution = 0.0;
  double searchCost = std::numeric_limits<double>::quiet_NaN();  // [m] of the last solution

  // Per-query data, cell lattice.
  struct Source {
    GridCell cell;
    double entryYaw = 0.0;
    Pose2 start;            // the start it connects
    double distance = 0.0;  // start -> cell centre [m]
    int known = 1;          // its motions: 1 free, -1 collide, 0 not checked yet (lazy)
  };
  struct GoalLink {
    GridCell cell;
    int goal = 0;      // index into goals
    double yaw = 0.0;  // heading of the connecting move (or the goal's yaw if zero-length)
    int known = 1;     // its motions: 1 free, -1 collide, 0 not checked yet (lazy, generic path)
  };
  std::vector<Source> sources;
  std::vector<Pose2> starts;
  std::vector<Pose2> goals;
  std::vector<GoalLink> links;
  std::optional<GoalLink> reachedLink;  // set by the goal test
  bool hadSearch = false;
  bool lastHeading = false;  // the last search was on the heading lattice

  // Per-query data, heading lattice. A connection's fixed part, checked once: a -> b -> c.
  // Start: the start, turned to the drive yaw, at the cell centre. Goal: the cell centre at the
  // drive yaw, the goal position, the goal.
  struct Drive {
    Pose2 a, b, c;
    int known = 0;  // 0 unknown, 1 free, -1 collides
  };
  struct HSource {
    int start = 0;
    int drive = 0;
    HeadingState state;  // after the last turn, from the drive yaw to a lattice heading
  };
  struct HLink {
    int goal = 0;
    int drive = 0;
  };
  std::vector<Drive> drives;
  std::vector<HSource> hsources;
  std::vector<HLink> hlinks;
  std::vector<HeadingGoalLink> hlinkSpecs;

  void clearQuery() {
    hadSearch = false;
    clearance = ClearanceCost{};
    exhausted = false;
    solvedLattice = nullptr;
    solvedSearch = nullptr;
    solvedResolution = 0.0;
    searchCost = std::numeric_limits<double>::quiet_NaN();
    sources.clear();
    starts.clear();
    goals.clear();
    links.clear();
    reachedLink.reset();
    lastHeading = false;
    drives.clear();
    hsources.clear();
    hlinks.clear();
    hlinkSpecs.clear();
  }
};

}  // namespace wmrnav
