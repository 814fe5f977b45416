// Validity of lattice nodes and edges for wmrnav::AStar, behind one interface with two
// implementations:
//  * CSpaceLatticeValidity: the SpaceInformation's checker is wmrnav::FootprintValidityChecker
//    (SE2, or 2-D RealVector with a point robot). Map-derived data is built under the planner's
//    termination condition: the per-heading configuration space (HeadingCSpace: the lattice
//    headings on the heading lattice, the 8 directions on the cell lattice) for a footprint, the
//    ConfigurationGrid for a point robot. Moves and turn sectors are table lookups; exact
//    CollisionWorld checks run only where a layer is uncertain, cached.
//  * GenericLatticeValidity: any other StateValidityChecker: si->isValid at lattice nodes and
//    si->checkMotion for every move and rotation, cached per query.
// Both answer exactly what si->isValid / si->checkMotion would accept or stricter (never a pose
// or motion they reject); the planner re-verifies the returned path with the SpaceInformation.
// Caches live as long as the object: the planner makes a new one per query (clear() forgets).
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <unordered_map>
#include <vector>

#include "wmrnav/grid/DistanceField.h"
#include "wmrnav/grid/Lattice.h"
#include "wmrnav/planning/HeadingLatticeSearch.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class FootprintValidityChecker;

class LatticeValidity {
 public:
  /// `headings`: 0 = the cell lattice (8 directions), else the heading lattice's heading count.
  LatticeValidity(ompl::base::SpaceInformationPtr si, const Lattice& lattice, bool se2,
                  int headings);
  virtual ~LatticeValidity();
  LatticeValidity(const LatticeValidity&) = delete;
  LatticeValidity& operator=(const LatticeValidity&) = delete;

  /// The implementation for the SpaceInformation's checker (footprint checker: the
  /// configuration space; otherwise generic). margin [m] > 0: the configuration space is built
  /// for the footprint grown by it (lattice moves and turns keep it; connections checked with
  /// si, i.e. the real footprint); the generic implementation ignores it (AStar refuses).
  static std::unique_ptr<LatticeValidity> make(const ompl::base::SpaceInformationPtr& si,
                                               const Lattice& lattice, bool se2, int headings,
                                               double margin = 0.0);

  /// Builds map-derived data under `stop`; false when stopped (call again to resume).
  virtual bool prepare(const std::function<bool()>& stop) = 0;
  /// CPU seconds spent in prepare().
  double buildSeconds() const { return buildSeconds_; }
  /// Exact collision checks run so far (configuration space / grid; 0 on the generic path).
  virtual std::uint64_t exactChecks() const { return 0; }
  /// Whether this is the configuration-space (fast) path.
  virtual bool fast() const = 0;
  /// The distance field of the lattice (DistanceField.h; the clearance cost, any-angle line of
  /// sight), built on first use after prepare() and kept as long as this object; nullptr on the
  /// generic path (no map to rasterise). Footprint robots: from the configuration space's
  /// obstacle raster, a lower bound of the distance to the obstacles; point robots: from the
  /// grid's blocked cells (exact for a grid map aligned with the lattice). The lattice's outside
  /// counts as blocked.
  virtual const DistanceField* distanceField() { return nullptr; }

  /// Starts a query: expensive checks poll ptc (every 16) and set timedOut().
  void begin(const ompl::base::PlannerTerminationCondition& ptc);
  bool timedOut() const { return timedOut_; }

  // ---- cell lattice (8 directions, heading of direction d = griddir::heading(d)) ----
  /// A candidate for a start/goal connection (inside, not certainly blocked).
  virtual bool cellUsable(int x, int y) = 0;
  /// The blocked bitmap for CellLatticeSearch::setMap (nonzero = never entered).
  virtual std::vector<std::uint8_t> cellBitmap() = 0;
  /// The bitmap is exact (a point robot on its own grid): no per-edge call needed.
  virtual bool cellBitmapExact() const { return false; }
  /// The move from (x, y) to its neighbour in direction d, heading along d.
  virtual bool cellMove(int x, int y, int d) = 0;
  /// Turning in place at (x, y) between the lattice directions dirIn and dirOut.
  virtual bool cellTurn(int x, int y, int dirIn, int dirOut) = 0;
  /// Turning in place at (x, y) between two arbitrary yaws (connections, any-angle vertices).
  virtual bool cellTurnYaw(int x, int y, double from, double to);
  /// The straight move from the centre of (x0, y0) to the centre of (x1, y1), heading along it
  /// (segmentYaw) all the way: the any-angle line of sight, never accepted where si->checkMotion
  /// of that motion rejects it. Along a lattice direction it is the chain of cellMove steps (the
  /// same swept set); otherwise the configuration-space path proves it free when the
  /// DistanceField's bound along it exceeds the footprint's circumscribed radius + 1 um, else
  /// runs the exact CollisionWorld::motionInCollision; the generic path si->checkMotion. Cached.
  virtual bool cellSegment(int x0, int y0, int x1, int y1) = 0;
  /// The heading of the segment from cell (x0, y0) to (x1, y1): griddir::heading(d) along a
  /// lattice direction d (bit-identical to the lattice moves), else atan2.
  static double segmentYaw(int x0, int y0, int x1, int y1);
  /// The lattice direction of (dx, dy) (a positive multiple of a griddir step) and the number of
  /// steps, or -1.
  static int latticeDirection(int dx, int dy, int& steps);

  // ---- heading lattice (HeadingLatticeSearch states) ----
  /// The search whose state indexing and moves the heading-lattice queries use.
  void setHeadingSearch(const HeadingLatticeSearch* s) { hsearch_ = s; }
  /// A candidate for a start/goal connection (inside, not Blocked at every heading).
  virtual bool headingCellUsable(int x, int y) = 0;
  /// One step forward from a (a backward move is the same segment from the other end).
  virtual bool headingForward(const HeadingState& a) = 0;
  /// Turning in place from a.h to the next heading (CCW).
  virtual bool headingTurn(const HeadingState& a) = 0;
  /// Turning in place at (x, y) between two arbitrary yaws (connections).
  virtual bool headingTurnYaw(int x, int y, double from, double to);

  /// The exact motion a -> b by si->checkMotion. The generic path records the motions it accepts
  /// (accepted()), so the path it returns needs no second si->checkMotion of the same motions.
  /// When the SpaceInformation's motion validator is OMPL's own DiscreteMotionValidator, the
  /// same subdivision is run here on preallocated states (the same states, the same order, so
  /// the same answer), and `endValid` = b is already known valid skips its second si->isValid.
  bool motion(const Pose2& a, const Pose2& b, bool endValid = false);
  /// Whether si->checkMotion accepted exactly a -> b during this object's life (generic path;
  /// always false on the configuration-space path, whose paths are fully re-verified).
  bool accepted(const Pose2& a, const Pose2& b) const;
  /// The same, counted as an expensive check (polls the ptc every 16).
  bool expensiveMotion(const Pose2& a, const Pose2& b) {
    expensive();
    return motion(a, b);
  }

 protected:
  /// Counts an expensive check; polls the ptc every 16.
  void expensive();
  /// Polls the ptc every 16 exact checks run elsewhere (the configuration space).
  void pollExact();
  ompl::base::State* st(int i) { return scratch_[i]; }
  Pose2 centre(int x, int y, double yaw) const;

  bool recordMotions_ = false;  // set by the generic implementation
  ompl::base::SpaceInformationPtr si_;
  Lattice lattice_;
  bool se2_;
  int headings_;
  const HeadingLatticeSearch* hsearch_ = nullptr;
  double buildSeconds_ = 0.0;

 private:
  // DiscreteMotionValidator::checkMotion on scratch_[3] and a reused queue of (first, last).
  bool discreteMotion(const ompl::base::State* s1, const ompl::base::State* s2, bool endValid);
  bool discrete_ = false;
  std::vector<std::pair<int, int>> queue_;
  std::vector<ompl::base::State*> scratch_;
  const ompl::base::PlannerTerminationCondition* ptc_ = nullptr;
  bool timedOut_ = false;
  unsigned expensive_ = 0;
  std::uint64_t polledAt_ = 0;
  // Accepted motions, appended (a solve's few hundred cost no hashing or node allocation) and
  // sorted once, on the first accepted() query (the path's verification).
  mutable std::vector<std::array<double, 6>> accepted_;
  mutable std::size_t acceptedSorted_ = 0;

 protected:
  /// Cached segment verdicts of this query: key = index(a) * cells + index(b).
  std::unordered_map<std::uint64_t, bool> segments_;
  std::uint64_t segmentKey(int x0, int y0, int x1, int y1) const {
    return std::uint64_t(lattice_.index(x0, y0)) * lattice_.cellCount() + lattice_.index(x1, y1);
  }
};

}  // namespace wmrnav
