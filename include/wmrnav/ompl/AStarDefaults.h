// The automatic choices of wmrnav::AStar (lattice = auto, headings = 0, resolution = 0): pure
// functions of what the planner knows about the problem, kept apart from the planner so the rule
// is one readable place (docs/plugins.md, "Automatic choices", documents the same rule).
//
// The rule:
//  * lattice: "heading" when the space is SE2, the checker is wmrnav's footprint checker and the
//    footprint is not close to a disc (inscribed < kDiscRatio x circumscribed radius); else
//    "cell" (discs, near-squares and point robots turn in place for free; a plain
//    StateValidityChecker tells nothing about the footprint).
//  * headings: 32 when the footprint is elongated (circumscribed >= kElongated x inscribed: a car
//    leaving a parallel spot needs turn steps of 8-14 deg), else 16.
//  * resolution: a point robot on a grid map on the fast path plans on the map's own cells (the
//    exact bitmap search). Otherwise the largest of: sqrt(area / kAutoCells) (kAutoCells / 4 on
//    the heading lattice, whose states are cells x headings), the map's cell, and a quarter of
//    the footprint's inscribed diameter (on the cell lattice with a near-disc footprint, inscribed
//    >= kDiscRatio x circumscribed: its inscribed radius); without a footprint the last term is
//    the validity-checking resolution x the space's maximum extent (what si->checkMotion resolves
//    anyway).
//  * coarse-to-fine (automatic resolution, cell lattice, plain StateValidityChecker only): the
//    search runs first on lattices kCoarseMaxFactor, ..., 4, 2 times coarser (those at least
//    kCoarseMinCells cells across) and on the next finer one only when a coarser one has no
//    path; the finest is the resolution above, so resolution completeness is kept. Each edge is
//    still checked by si->checkMotion (at the space's validity-checking resolution), so a coarse
//    path is as valid as a fine one; it is optimal on its own lattice only.
#pragma once

#include <string>
#include <vector>

namespace wmrnav {

/// What the automatic rules look at (filled by the planner's setup() from the SpaceInformation).
struct AStarProblemTraits {
  bool se2 = false;               ///< the state space is SE2 (else 2-D RealVector)
  bool footprintChecker = false;  ///< the checker is a wmrnav::FootprintValidityChecker
  bool fastPath = false;          ///< the planner uses the footprint checker's scene directly
  bool pointRobot = true;         ///< no footprint (or a point robot)
  double inscribedRadius = 0.0, circumscribedRadius = 0.0;  ///< of the footprint [m]
  double width = 0.0, height = 0.0;                         ///< extent of the x-y bounds [m]
  double mapCell = 0.0;  ///< the scene's grid map cell [m], 0 without a grid map
  /// si->getStateValidityCheckingResolution() x the space's maximum extent [m].
  double validityResolution = 0.0;
};

/// The planner's settings that may be automatic (0 / "auto" = automatic).
struct AStarSettings {
  std::string lattice = "auto";  ///< "auto", "cell", "heading"
  int headings = 0;              ///< 0, 8, 16, 32
  double resolution = 0.0;       ///< [m], 0 = automatic
};

/// What the rules chose.
struct AStarChoices {
  bool headingLattice = false;
  int headings = 16;
  double resolution = 0.0;
  /// Coarse-to-fine: the factors of the coarse levels, coarsest first (empty: none).
  std::vector<int> coarseFactors;
  /// One line, e.g. "lattice heading (auto), 32 headings (auto), resolution 0.553150 m (auto)",
  /// with ", coarse-to-fine x4 x2" when coarse levels are used.
  std::string note;
};

namespace astar_defaults {

/// Inscribed / circumscribed radius at or above which a footprint counts as a disc.
constexpr double kDiscRatio = 0.68;
/// Circumscribed / inscribed radius at or above which a footprint counts as elongated.
constexpr double kElongated = 1.75;
/// Lattice cells the extent term allows on the cell lattice (2^20).
constexpr double kAutoCells = 1048576.0;
/// The coarsest coarse-to-fine level (a power of 2), and the fewest cells across a level.
/// (Measured on OMPL's env1 / circles harness: a failed very coarse level costs little, a solved
/// one saves most of the edge checks; 4 x 4-cell levels still find env1's path.)
constexpr int kCoarseMaxFactor = 16;
constexpr double kCoarseMinCells = 4.0;

/// lattice = auto: true for the heading lattice.
bool autoHeadingLattice(const AStarProblemTraits& p);
/// headings = 0: 32 or 16.
int autoHeadings(const AStarProblemTraits& p);
/// resolution = 0 on the given lattice [m].
double autoResolution(const AStarProblemTraits& p, bool headingLattice);
/// Coarse-to-fine factors (coarsest first) for a lattice of the given resolution; empty unless
/// the resolution is automatic, the lattice is the cell lattice and the checker is not wmrnav's.
std::vector<int> coarseFactors(const AStarProblemTraits& p, const AStarSettings& s,
                               bool headingLattice, double resolution);
/// Applies the rules to the settings that are automatic.
AStarChoices choose(const AStarProblemTraits& p, const AStarSettings& s);

/// Clearance-aware cost defaults (AStar::setClearanceWeight etc., docs/clearance.md): the extra
/// travel cost per unit length is kClearanceWeight x exp(-kClearanceDecay x c) where the
/// footprint's clearance estimate c [m] is below kClearanceRange; cells below the floor,
/// kClearanceFloorFraction x the bottleneck clearance of the widest corridor between start and
/// goal capped at kClearanceCap, are not entered (away from start and goal).
constexpr double kClearanceWeight = 0.5;
constexpr double kClearanceDecay = 10.0;  // 1/m
constexpr double kClearanceRange = 0.3;   // m
constexpr double kClearanceFloorFraction = 0.6;
constexpr double kClearanceCap = 0.3;  // m

}  // namespace astar_defaults
}  // namespace wmrnav
