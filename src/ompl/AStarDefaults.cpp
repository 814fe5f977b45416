#include "wmrnav/ompl/AStarDefaults.h"

#include <algorithm>
#include <cmath>

namespace wmrnav {
namespace astar_defaults {

bool autoHeadingLattice(const AStarProblemTraits& p) {
  return p.se2 && p.footprintChecker && !p.pointRobot &&
         p.inscribedRadius < kDiscRatio * p.circumscribedRadius;
}

int autoHeadings(const AStarProblemTraits& p) {
  return !p.pointRobot && p.circumscribedRadius >= kElongated * p.inscribedRadius ? 32 : 16;
}

double autoResolution(const AStarProblemTraits& p, bool headingLattice) {
  if (p.fastPath && p.pointRobot && p.mapCell > 0.0) return p.mapCell;  // exact bitmap search
  const double cap = headingLattice ? kAutoCells / 4.0 : kAutoCells;
  const double rExt = std::sqrt(p.width * p.height / cap);
  const bool footprint = p.footprintChecker && !p.pointRobot;
  // The footprint term: a quarter of the inscribed diameter; on the cell lattice with a near-disc
  // footprint (the automatic cell-lattice case) its inscribed radius, i.e. the robot spans two
  // cells. That lattice turns in place for free; a corridor is found once it is wider than the
  // robot's turning disc plus one cell, and the search needs 4x fewer cells than at a quarter
  // (the ROS-map queries with a 0.30 m square: 0.15 m cells, 18 k instead of 72 k expansions).
  const bool disc = p.inscribedRadius >= kDiscRatio * p.circumscribedRadius;
  const double rFp = !headingLattice && disc ? p.inscribedRadius : 2.0 * p.inscribedRadius / 4.0;
  return std::max({rExt, p.mapCell, footprint ? rFp : p.validityResolution});
}

std::vector<int> coarseFactors(const AStarProblemTraits& p, const AStarSettings& s,
                               bool headingLattice, double resolution) {
  std::vector<int> f;
  if (s.resolution > 0.0 || p.footprintChecker || (headingLattice && p.se2) || !(resolution > 0.0))
    return f;
  const double across = std::min(p.width, p.height) / resolution;
  for (int k = kCoarseMaxFactor; k >= 2; k /= 2)
    if (across / k >= kCoarseMinCells) f.push_back(k);
  return f;
}

AStarChoices choose(const AStarProblemTraits& p, const AStarSettings& s) {
  AStarChoices c;
  const bool autoLattice = s.lattice == "auto";
  c.headingLattice = autoLattice ? autoHeadingLattice(p) : s.lattice == "heading";
  c.headings = s.headings != 0 ? s.headings : autoHeadings(p);
  c.resolution = s.resolution > 0.0 ? s.resolution : autoResolution(p, c.headingLattice);
  c.note =
      "lattice " + std::string(c.headingLattice ? "heading" : "cell") +
      (autoLattice ? " (auto)" : "") +
      (c.headingLattice
           ? ", " + std::to_string(c.headings) + " headings" + (s.headings == 0 ? " (auto)" : "")
           : std::string()) +
      ", resolution " + std::to_string(c.resolution) + " m" + (s.resolution > 0.0 ? "" : " (auto)");
  c.coarseFactors = coarseFactors(p, s, c.headingLattice, c.resolution);
  if (!c.coarseFactors.empty()) {
    c.note += ", coarse-to-fine";
    for (int k : c.coarseFactors) c.note += " x" + std::to_string(k);
  }
  return c;
}

}  // namespace astar_defaults
}  // namespace wmrnav
