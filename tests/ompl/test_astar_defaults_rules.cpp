// The automatic-choice rules of wmrnav::AStar (AStarDefaults.h), as pure functions.
#include <gtest/gtest.h>

#include <cmath>

#include "wmrnav/ompl/AStarDefaults.h"

using namespace wmrnav;

namespace {
AStarProblemTraits footprint(double rIn, double rCirc) {
  AStarProblemTraits p;
  p.se2 = true;
  p.footprintChecker = true;
  p.fastPath = true;
  p.pointRobot = false;
  p.inscribedRadius = rIn;
  p.circumscribedRadius = rCirc;
  p.width = 20.0;
  p.height = 10.0;
  return p;
}
}  // namespace

TEST(AStarDefaults, LatticeFollowsTheFootprintShape) {
  // A car (1.0 x 0.45 half-extents): heading lattice, 32 headings (elongated).
  const AStarProblemTraits car = footprint(0.45, std::hypot(1.0, 0.45));
  EXPECT_TRUE(astar_defaults::autoHeadingLattice(car));
  EXPECT_EQ(astar_defaults::autoHeadings(car), 32);
  // A square: inscribed / circumscribed = 0.707 >= 0.68: the cell lattice.
  const AStarProblemTraits square = footprint(0.15, 0.15 * std::sqrt(2.0));
  EXPECT_FALSE(astar_defaults::autoHeadingLattice(square));
  EXPECT_EQ(astar_defaults::autoHeadings(square), 16);
  // A 2-D RealVector space or a plain checker: never the heading lattice.
  AStarProblemTraits rv = car;
  rv.se2 = false;
  EXPECT_FALSE(astar_defaults::autoHeadingLattice(rv));
  AStarProblemTraits plain = car;
  plain.footprintChecker = false;
  EXPECT_FALSE(astar_defaults::autoHeadingLattice(plain));
}

TEST(AStarDefaults, ResolutionRule) {
  // Footprint: a quarter of the inscribed diameter, unless the extent term is larger.
  AStarProblemTraits p = footprint(0.4, 1.0);
  EXPECT_DOUBLE_EQ(astar_defaults::autoResolution(p, false), 0.2);
  // A near-disc footprint (the automatic cell-lattice case, 0.30 m square): on the cell lattice
  // its inscribed radius, on the heading lattice a quarter of the inscribed diameter.
  const AStarProblemTraits square = footprint(0.15, 0.15 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(astar_defaults::autoResolution(square, false), 0.15);
  EXPECT_DOUBLE_EQ(astar_defaults::autoResolution(square, true), 0.075);
  p.width = p.height = 2000.0;  // 4e6 m^2: sqrt(4e6 / 2^20) = 1.953; / 2^18: 3.906
  EXPECT_NEAR(astar_defaults::autoResolution(p, false), std::sqrt(4e6 / 1048576.0), 1e-12);
  EXPECT_NEAR(astar_defaults::autoResolution(p, true), std::sqrt(4e6 / 262144.0), 1e-12);
  // The map's cells bound it from below.
  AStarProblemTraits q = footprint(0.02, 0.05);
  q.mapCell = 0.05;
  EXPECT_DOUBLE_EQ(astar_defaults::autoResolution(q, false), 0.05);
  // A point robot on a grid map: the map's own cells.
  AStarProblemTraits point;
  point.footprintChecker = point.fastPath = true;
  point.mapCell = 1.0;
  point.width = point.height = 512.0;
  EXPECT_DOUBLE_EQ(astar_defaults::autoResolution(point, false), 1.0);
  // A plain checker: the validity-checking resolution x extent.
  AStarProblemTraits generic;
  generic.width = generic.height = 15.0;
  generic.validityResolution = 0.016 * std::hypot(15.0, 15.0);
  EXPECT_DOUBLE_EQ(astar_defaults::autoResolution(generic, false), generic.validityResolution);
}

TEST(AStarDefaults, ExplicitSettingsWinAndTheNoteSaysWhichWereAutomatic) {
  const AStarProblemTraits car = footprint(0.45, 1.1);
  AStarSettings s;
  AStarChoices c = astar_defaults::choose(car, s);
  EXPECT_TRUE(c.headingLattice);
  EXPECT_EQ(c.headings, 32);
  EXPECT_EQ(c.note, "lattice heading (auto), 32 headings (auto), resolution 0.225000 m (auto)");
  s.lattice = "cell";
  s.resolution = 0.1;
  c = astar_defaults::choose(car, s);
  EXPECT_FALSE(c.headingLattice);
  EXPECT_DOUBLE_EQ(c.resolution, 0.1);
  EXPECT_EQ(c.note, "lattice cell, resolution 0.100000 m");
  s.lattice = "heading";
  s.headings = 8;
  c = astar_defaults::choose(car, s);
  EXPECT_EQ(c.headings, 8);
  EXPECT_EQ(c.note, "lattice heading, 8 headings, resolution 0.100000 m");
}

TEST(AStarDefaults, CoarseToFineOnlyForPlainCheckersAtAutomaticResolution) {
  AStarProblemTraits generic;  // OMPL's env1: 15 x 15, validity resolution 0.016 x 21.2
  generic.width = generic.height = 15.0;
  generic.validityResolution = 0.016 * std::hypot(15.0, 15.0);
  AStarSettings s;
  AStarChoices c = astar_defaults::choose(generic, s);
  // 44 cells across: x8 (5.5 cells), x4 and x2; x16 (2.75 cells) is too coarse.
  EXPECT_EQ(c.coarseFactors, (std::vector<int>{8, 4, 2}));
  EXPECT_NE(c.note.find(", coarse-to-fine x8 x4 x2"), std::string::npos) << c.note;
  s.resolution = 0.1;  // an explicit resolution is used as given
  EXPECT_TRUE(astar_defaults::choose(generic, s).coarseFactors.empty());
  EXPECT_TRUE(astar_defaults::choose(footprint(0.2, 0.25), AStarSettings{}).coarseFactors.empty());
}
