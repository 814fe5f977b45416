// wmrnav::AStar: A* on a lattice of cell centres over the state-space bounds, as an
// ompl::base::Planner for ob::SE2StateSpace and 2-D ob::RealVectorStateSpace.
// (Header in planning/ as the public name; the source is src/ompl/AStar.cpp since it uses OMPL.)
//
// Validity:
//  * fast path: the SpaceInformation's checker is wmrnav::FootprintValidityChecker and the space
//    is SE2 (or 2-D RealVector with a point robot). setup() builds a ConfigurationGrid (module
//    grid) once: cells Free at any heading / Blocked at any heading / Uncertain; Uncertain cells
//    get exact CollisionWorld checks of the footprint heading along each move and of each 45 deg
//    sector of rotation in place, cached per cell. For a point robot on an aligned grid map the
//    search is the plain bitmap search (no per-edge calls).
//  * generic path: any other StateValidityChecker. si->isValid at lattice nodes (per cell and
//    heading on SE2, cached), si->checkMotion for every move and rotation (cached).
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
#pragma once

#include <ompl/base/Planner.h>

#include <atomic>
#include <memory>
#include <string>

#include "wmrnav/grid/Lattice.h"

namespace wmrnav {

class AStar : public ompl::base::Planner {
 public:
  explicit AStar(const ompl::base::SpaceInformationPtr& si);
  ~AStar() override;

  /// EXACT_SOLUTION; INVALID_START / INVALID_GOAL; UNRECOGNIZED_GOAL_TYPE (not a GoalRegion);
  /// TIMEOUT (ptc polled every <= 128 expansions and every 16 exact checks); ABORT when the
  /// lattice has no path (OPEN exhausted) or max_expansions is hit, or APPROXIMATE_SOLUTION to
  /// the expanded node closest to the goal when approximate_solutions is on. Never throws.
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  /// Builds the lattice (and the configuration grid on the fast path). Throws ompl::Exception
  /// for an unsupported state space or unbounded bounds.
  void setup() override;
  /// The lattice nodes expanded by the last solve (heading = entry direction on SE2) with their
  /// parent edges, plus the start state(s): vertices = expansions + starts, edges = expansions.
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Lattice cell size [m]; 0 = automatic (the scene grid's resolution on a grid scene with the
  /// fast path, else 0.05 m).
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

  /// After setup(): whether the wmrnav fast path is used, and the lattice.
  bool usesFastPath() const;
  const Lattice& lattice() const;
  /// Counters of the last solve.
  std::uint64_t expansions() const { return expansions_.load(); }
  std::size_t maxOpenSize() const { return maxOpen_.load(); }
  /// Euclidean (x, y) length of the last solution [m], 0 if none.
  double lastPathLength() const { return lastLength_; }

 private:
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
  double lastLength_ = 0.0;
};

}  // namespace wmrnav
