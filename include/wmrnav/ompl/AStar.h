// wmrnav::AStar: A* (the paper's Section 3.1) on a lattice of cell centres over the state-space
// bounds, as an ompl::base::Planner for ob::SE2StateSpace and 2-D ob::RealVectorStateSpace.
//
// Contract: solve(ptc) returns EXACT_SOLUTION, INVALID_START / INVALID_GOAL, TIMEOUT, ABORT (no
// path on the lattice) or APPROXIMATE_SOLUTION, with lastFailure() saying why; it never throws.
// clear() forgets everything a query produced, the map-derived configuration space included, and
// solve() rebuilds that under its ptc, so benchmark runs are cold. Every state and motion of the
// returned path is re-verified with si->isValid / si->checkMotion.
//
// Lattices: "cell" (A* over cells, the robot heads along each move and turns in place at cell
// centres) and "heading" ((cell, heading) states, forward/backward moves, turns between
// neighbouring headings: the kinematically correct lattice of a differential drive). Defaults are
// automatic (AStarDefaults.h). Validity: LatticeValidity (table lookups in the per-heading
// configuration space for wmrnav's footprint checker, cached generic calls otherwise).
// The search is module planning's one engine (AStarSearch.h); with any_angle (cell lattice,
// default on) Lazy Theta* over the same cells (AnyAngleCellSearch.h), a shortcut being a straight
// drive whose swept footprint is checked exactly (LatticeValidity::cellSegment).
// Why a lattice and not sampling: the paper's planner, resolution-complete and optimal on its
// lattice. Parameters, path conventions (rotation states, backward moves), connections and the
// remaining conservativeness: docs/plugins.md, "wmrnav::AStar in detail". Sources by job:
// AStar.cpp, AStarCellLattice.cpp, AStarHeadingLattice.cpp, LatticePlanner, LatticeConnections.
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
  /// Safety margin [m] >= 0 (default 0): lattice moves and turns keep the footprint grown by it
  /// (Polygon::buffered; a point robot becomes a disc of that radius) clear of obstacles, so the
  /// path keeps room for tracking error. The start / goal connections are checked with the real
  /// footprint (a start parked near a wall stays usable). Fast path only: with another checker
  /// solve() fails (ABORT, lastFailure says why) rather than ignore it.
  void setMargin(double m);
  double getMargin() const { return margin_; }
  /// Any-angle search on the cell lattice (default true): Lazy Theta* parent shortcuts
  /// (AnyAngleCellSearch.h), each a straight drive between cell centres whose swept footprint
  /// is checked exactly (LatticeValidity::cellSegment) with the turns in place at its ends.
  /// Ignored on the heading lattice (said in automaticChoices()).
  /// Ignored (said so) with connectivity 4.
  void setAnyAngle(bool b);
  bool getAnyAngle() const { return anyAngle_; }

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
  /// Heading lattice with the cost layer on: the heuristic is the least cost to the goal over the
  /// lattice's 2-D relaxation (CostToGoHeuristic, SearchParams::costHeuristic; default true),
  /// admissible and consistent, so the path's cost is the same optimum with far fewer
  /// expansions. false: the octile / euclidean norm. Ignored on the cell lattice.
  void setCostHeuristic(bool b) { costHeuristic_ = b; }
  bool getCostHeuristic() const { return costHeuristic_; }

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
  /// The search's cost of the last solution [m]: lengths x (1 + cost layer), turn and reverse
  /// costs, connections included (what A* minimised); NaN when the last solve found none.
  double lastSearchCost() const;

 private:
  void resetCaches();
  /// Builds the map-derived data under ptc; false when ptc stopped it.
  bool prepareMap(const ompl::base::PlannerTerminationCondition& ptc);
  /// The TIMEOUT of a map build stopped by the ptc.
  ompl::base::PlannerStatus mapTimeout();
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
  std::string anyAngleNote() const;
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
  double margin_ = 0.0;
  bool anyAngle_ = true;  // cell lattice only (anyAngleNote())
  double clearanceWeight_ = astar_defaults::kClearanceWeight;
  double clearanceDecay_ = astar_defaults::kClearanceDecay;
  double clearanceRange_ = astar_defaults::kClearanceRange;
  double clearanceFloor_ = -1.0;  // < 0: auto (astar_defaults::kClearanceFloorFraction)
  bool costHeuristic_ = true;
  std::string setupNote_, clearanceNote_;
  // autoNote_ holds more than setupNote_ + anyAngleNote() (a clearance note, a fallback): the
  // generic path, which adds nothing, rebuilds it only then (no string work per solve).
  bool autoNoteExtended_ = false;
};

}  // namespace wmrnav
