// wmrnav::AStar: A* on a lattice of cell centres over the state-space bounds, as an
// ompl::base::Planner for ob::SE2StateSpace and 2-D ob::RealVectorStateSpace.
// Sources by job: AStar.cpp (parameters, setup, clear, solve, planner data), AStarCellLattice.cpp
// and AStarHeadingLattice.cpp (the two searches), AStarDefaults (automatic choices),
// LatticePlanner (query, path submission), LatticeValidity (configuration-space and generic
// validity), LatticeConnections (start / goal connections).
//
// Defaults (issue 11): lattice, headings and resolution are automatic (setLattice / setHeadings /
// setResolution below; docs/plugins.md): the heading lattice unless the footprint is close to a
// disc. The search is the one engine of module planning (AStarSearch.h) over the cell or heading
// lattice domain.
// OMPL contract: clear() forgets everything a query produced, the validity caches and the
// map-derived configuration space included; solve() builds that under its ptc (cold runs,
// solve(t) returns within a few ms of t on any map). lastFailure() says why a solve failed.
//
// Validity:
//  * fast path: the SpaceInformation's checker is wmrnav::FootprintValidityChecker and the space
//    is SE2 (or 2-D RealVector with a point robot). solve() builds the per-heading configuration
//    space (HeadingCSpace, module grid; 8 directions on the cell lattice, the lattice headings on
//    the heading lattice): moves and turn sectors are table lookups, exact CollisionWorld checks
//    only where a layer is uncertain, cached. For a point robot on an aligned grid map the search
//    is the plain bitmap search (ConfigurationGrid, no per-edge calls).
//  * generic path: any other StateValidityChecker. si->isValid at lattice nodes (per cell and
//    heading on SE2, cached), si->checkMotion for every move and rotation (cached). At the
//    automatic resolution on the cell lattice it solves coarse-to-fine (AStarDefaults.h) and
//    returns the unmerged lattice path (its motions are the si->checkMotion calls of the search).
// On SE2 the robot heads along each move and turns in place at lattice vertices (the path has a
// rotation state there); the last state has the goal's yaw. Every state and motion of the
// returned path is re-verified with si->isValid / si->checkMotion.
//
// Remaining conservativeness (documented, never unsafe):
//  * the search is over cells, not (cell, heading): a cell keeps the entry direction of its best
//    parent, so a turn that would only be possible when arriving from another direction is not
//    found;
//  * diagonal moves also need both orthogonal neighbour cells not Blocked (no corner cutting);
//  * start/goal connect only to the 3 x 3 lattice cells around them; the goal-connection cost is
//    not part of A*'s ordering (suboptimal by at most ~1.5 cells).
//
// "lattice" = "heading" (SE2 only; on a 2-D RealVector space it is the same as "cell"): A* over
// (cell, heading) states (HeadingLatticeSearch, module planning), the kinematically correct lattice
// of a differential drive. Moves: one lattice step forward or (reverse = true) backward along the
// heading (headings = 8: the 8 neighbours; 16: also the knight moves (2, 1), ...; 32: also
// (4, 1), (4, 3), ...; yaw = atan2 of the step), cost = its length (x reverse_cost backward);
// turning in place to the next heading, cost = turn_cost [m per rad] x the angle (0: A*
// minimises the x-y length; equal-cost paths are ordered by total rotation, 1 m of backward
// travel counting as 0.1 rad, so forward is preferred when it turns no more). The octile
// heuristic becomes the 16- / 32-grid distance with 16 / 32 headings (the 8-grid octile
// overestimates a knight move: 1 + sqrt2 > sqrt5); "euclidean" and "zero" as usual. 32 headings
// (turn steps 8-14 deg) get a car out of a parallel parking spot where it can turn only
// ~0.2 rad (Bench-MR parking3 #4), which 16 (steps 18-27 deg) cannot.
//  * validity, fast path: a move whose cells passed through are all Free (for an 8-neighbour
//    move: both ends) and a rotation in a Free cell need no check (Free = footprint free at
//    any heading within half a diagonal step of the centre); Blocked cells are never entered;
//    everything else is one CollisionWorld::motionInCollision, cached per (cell, heading, move).
//    Generic path: si->isValid per (cell, heading) and si->checkMotion per move, cached.
//  * start: the 3 x 3 cells around it (turn to face the cell centre and drive forward or, with
//    reverse, face away and drive backward: both are candidates; then turn to the two lattice
//    headings around that direction) and the cells whose centres lie within one cell of the
//    start's heading line up to 3 m ahead and behind (forward or backward, whichever turn is
//    smaller; the turn is only atan(lateral / distance): what a car parked in a bay can do).
//    Goal: the same cells around the goal and its heading line, arriving forward or backward,
//    then the final turn to the goal's yaw. Connections are checked with
//    si->checkMotion lazily, when A* pops them, and their costs are part of A*'s ordering (the
//    result is optimal over lattice paths plus connections with weight 1). A valid start whose
//    connections all collide gives ABORT (or TIMEOUT), never INVALID_START.
//  * the path: states (x, y, yaw) in order; rotations are consecutive states at the same
//    position; a backward move is two consecutive states with the same yaw whose displacement
//    points against the yaw (cos(yaw) dx + sin(yaw) dy < 0): that is how consumers detect
//    reversal. Straight runs with the same yaw and direction of travel are merged.
//  * getPlannerData: vertices = expanded (cell, heading) states + starts.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "wmrnav/grid/Lattice.h"
#include "wmrnav/ompl/AStarDefaults.h"
#include "wmrnav/ompl/LatticePlanner.h"
#include "wmrnav/ompl/LatticeValidity.h"
#include "wmrnav/planning/CellLatticeSearch.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class AStar : public LatticePlanner {
 public:
  explicit AStar(const ompl::base::SpaceInformationPtr& si);
  ~AStar() override;

  /// EXACT_SOLUTION; INVALID_START / INVALID_GOAL; UNRECOGNIZED_GOAL_TYPE (not a GoalRegion);
  /// TIMEOUT (ptc polled every <= 128 expansions and every 16 exact checks); ABORT when the
  /// lattice has no path (OPEN exhausted) or max_expansions is hit, or APPROXIMATE_SOLUTION to
  /// the expanded node closest to the goal when approximate_solutions is on. Never throws.
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  /// Chooses the lattice (automatic settings) and sizes it; map-derived data is built by solve().
  /// Throws ompl::Exception for an unsupported state space, unbounded bounds or a lattice above
  /// Lattice::kMaxCells.
  void setup() override;
  /// The lattice nodes expanded by the last solve (heading = entry direction on SE2) with their
  /// parent edges, plus the start state(s): vertices = expansions + starts, edges = expansions.
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Lattice cell size [m]; 0 = automatic (AStarDefaults.h): a point robot on a grid map uses
  /// the map's cells; otherwise the largest of sqrt(area / 2^20) (2^18 on the heading lattice),
  /// the map's cell, and a quarter of the footprint's inscribed diameter (without a footprint
  /// checker: the validity-checking resolution x the space's maximum extent).
  void setResolution(double r);
  double getResolution() const;
  void setConnectivity(int c);  ///< 4 or 8 (default 8)
  int getConnectivity() const { return connectivity_; }
  /// "octile" (default), "euclidean", "manhattan", "zero".
  void setHeuristic(const std::string& h);
  std::string getHeuristic() const;
  void setWeight(double w);  ///< >= 1
  double getWeight() const { return weight_; }
  void setMaxExpansions(unsigned long n) { maxExpansions_ = n; }  ///< 0 = unlimited
  unsigned long getMaxExpansions() const { return maxExpansions_; }
  void setApproximateSolutions(bool b) { approximate_ = b; }
  bool getApproximateSolutions() const { return approximate_; }
  /// "auto" (default: "heading" unless the footprint is close to a disc, inscribed radius >= 0.68
  /// x circumscribed, or the space is not SE2 / the checker is not a footprint checker), "cell"
  /// (the search over cells above) or "heading" (the (cell, heading) lattice).
  void setLattice(const std::string& l);
  std::string getLattice() const { return latticeSetting_; }
  /// The lattice in use after setup() ("cell" or "heading").
  std::string effectiveLattice() const { return headingLattice_ ? "heading" : "cell"; }
  /// 0 (default: automatic, 32 when circumscribed >= 1.75 x inscribed radius, else 16), 8, 16 or
  /// 32; "heading" lattice only.
  void setHeadings(int n);
  int getHeadings() const { return headingsSetting_; }
  int effectiveHeadings() const { return headings_; }
  /// One line: the lattice, headings and resolution setup() chose, and which were automatic;
  /// after a solve also its clearance settings (clearanceNote()).
  const std::string& automaticChoices() const { return autoNote_; }
  void setReverse(bool b) { reverse_ = b; }  ///< backward moves allowed (default true)
  bool getReverse() const { return reverse_; }
  void setReverseCost(double c);  ///< >= 1 (default 1), multiplies the length of backward moves
  double getReverseCost() const { return reverseCost_; }
  void setTurnCost(double c);  ///< >= 0 [m per rad] (default 0: rotations are free)
  double getTurnCost() const { return turnCost_; }

  // ---- clearance-aware cost (docs/clearance.md; both lattices, fast path only) ----
  // A move of length L costs L x (1 + mean extra cost of its cells), the extra cost of a cell
  // weight x exp(-decay x c) where the footprint's clearance estimate c = d - inscribed radius
  // (d: distance field at the cell centre) is below range, else 0; the heuristic stays admissible.
  // On the generic validity path there is no distance field: the cost is off and
  // automaticChoices() says so.
  /// >= 0 (default 0.5; 0 with clearance_floor = 0: today's shortest paths).
  void setClearanceWeight(double w);
  double getClearanceWeight() const { return clearanceWeight_; }
  void setClearanceDecay(double k);  ///< >= 0 [1/m] (default 10)
  double getClearanceDecay() const { return clearanceDecay_; }
  void setClearanceRange(double r);  ///< >= 0 [m] (default 0.3)
  double getClearanceRange() const { return clearanceRange_; }
  /// "auto" (default: 0.6) or a fraction f in [0, 1] (0 = no floor): cells whose clearance
  /// estimate is below f x min(bottleneck, 0.3 m), the bottleneck being that of the widest
  /// corridor between start and goal, are not entered (except near start and goal). When the
  /// search then finds no path it runs again without the floor (recorded in clearanceNote()).
  void setClearanceFloor(const std::string& f);
  std::string getClearanceFloor() const;
  /// One line: the clearance settings the last solve used (floor, bottleneck, fallbacks).
  const std::string& clearanceNote() const { return clearanceNote_; }

  /// After setup(): whether the wmrnav fast path is used, and the lattice.
  bool usesFastPath() const;
  const Lattice& lattice() const;
  /// Counters of the last solve.
  std::uint64_t expansions() const { return expansions_.load(); }
  std::size_t maxOpenSize() const { return maxOpen_.load(); }
  /// CPU seconds the last solve spent building map-derived data (configuration space).
  double lastMapBuildSeconds() const;
  /// Exact collision checks run by the configuration space / grid of the last solve (fast path).
  std::uint64_t exactChecks() const;
  /// The lattice resolution of the last solution [m] (a coarse level's, coarse-to-fine), 0 if
  /// none.
  double lastResolution() const;

 private:
  void resetCaches();
  /// Builds the map-derived data under ptc; false when ptc stopped it.
  bool prepareMap(const ompl::base::PlannerTerminationCondition& ptc);
  /// The cell-lattice search on one lattice; `last` = false (a coarse level): when it finds no
  /// path it returns without fail() and sets `finer`.
  ompl::base::PlannerStatus solveCell(const ompl::base::PlannerTerminationCondition& ptc,
                                      const ompl::base::GoalRegion* region, const Lattice& lat,
                                      LatticeValidity& v, CellLatticeSearch& search, bool last,
                                      bool& finer);

  /// The search on the lattice in use (coarse-to-fine levels first on the cell lattice).
  ompl::base::PlannerStatus solveLattices(const ompl::base::PlannerTerminationCondition& ptc,
                                          const ompl::base::GoalRegion* region);
  ompl::base::PlannerStatus solveHeading(const ompl::base::PlannerTerminationCondition& ptc,
                                         const ompl::base::GoalRegion* region);
  /// The clearance cost layer of this query (Impl::clearance) under ptc, with or without the
  /// floor; false when ptc stopped it.
  bool prepareClearance(const ompl::base::PlannerTerminationCondition& ptc, bool withFloor);
  /// The search options both lattices share (heuristic, weight, limits, ptc polling, progress).
  SearchParams searchParams(LatticeValidity& v, const ompl::base::PlannerTerminationCondition& ptc);
  void cellPlannerData(ompl::base::PlannerData& data) const;
  void headingPlannerData(ompl::base::PlannerData& data) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  double resolution_ = 0.0;
  int connectivity_ = 8;
  int heuristic_ = 0;  // GridHeuristic
  double weight_ = 1.0;
  unsigned long maxExpansions_ = 0;
  bool approximate_ = false;
  std::atomic<std::uint64_t> expansions_{0};
  std::atomic<std::size_t> maxOpen_{0}, openSize_{0};
  std::string latticeSetting_ = "auto", autoNote_;
  bool headingLattice_ = false;
  int headingsSetting_ = 0;
  int headings_ = 16;
  bool reverse_ = true;
  double reverseCost_ = 1.0;
  double turnCost_ = 0.0;
  double clearanceWeight_ = astar_defaults::kClearanceWeight;
  double clearanceDecay_ = astar_defaults::kClearanceDecay;
  double clearanceRange_ = astar_defaults::kClearanceRange;
  double clearanceFloor_ = -1.0;  // < 0: auto
  std::string setupNote_, clearanceNote_;
};

}  // namespace wmrnav
