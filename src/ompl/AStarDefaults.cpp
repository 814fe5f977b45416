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
  const double rFp = 2.0 * p.inscribedRadius / 4.0;
  return std::max({rExt, p.mapCell, footprint ? rFp : p.validityResolution});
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
  return c;
}

}  // namespace astar_defaults
}  // namespace wmrnav
