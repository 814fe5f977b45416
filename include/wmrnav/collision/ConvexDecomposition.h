// Splitting simple polygons into convex pieces, and occupancy grids into blocked rectangles:
// the shapes CollisionWorld hands to FCL (whose narrow phase needs convex geometry).
#pragma once

#include <vector>

#include "wmrnav/scene/OccupancyGrid.h"
#include "wmrnav/scene/Polygon.h"

namespace wmrnav {

/// Ear-clipping triangulation of a simple polygon (either orientation; collinear vertices
/// allowed). Triangles are counter-clockwise and cover the polygon exactly.
/// Throws GeometryError when the polygon is not simple or has fewer than 3 vertices.
std::vector<Polygon> triangulate(const Polygon& polygon);

/// Convex pieces covering a simple polygon exactly (interiors disjoint): ear clipping, then
/// Hertel–Mehlhorn merging of triangles across diagonals while the union stays convex (at most
/// 4x the optimal piece count). A convex input is returned as its single (CCW) piece.
std::vector<Polygon> convexDecomposition(const Polygon& polygon);

/// Blocked cells as half-open cell rectangles [x0, x1) x [y0, y1).
struct CellRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Covers exactly the grid's blocked cells (Occupied, and Unknown when unknownIsOccupied())
/// with disjoint rectangles, greedily: a maximal run along x, grown along y while the rows
/// below repeat it. Cells outside the grid are not included.
std::vector<CellRect> blockedRectangles(const OccupancyGrid& grid);

}  // namespace wmrnav
