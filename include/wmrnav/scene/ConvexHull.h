// Convex hull of a point set without allocation (Andrew's monotone chain): the one hull behind
// Polygon::convexHull and the swept-footprint checks of CollisionWorld.
#pragma once

#include <vector>

#include "wmrnav/scene/Polygon.h"

namespace wmrnav {

/// Convex hull of `pts` into `hull`: counter-clockwise, collinear points dropped; fewer than 3
/// vertices when `pts` are collinear or fewer than 3 distinct. Sorts and de-duplicates `pts` in
/// place and reuses `hull`'s storage, so a hot loop with thread_local buffers allocates nothing.
void convexHullInto(std::vector<Polygon::Point>& pts, std::vector<Polygon::Point>& hull);

}  // namespace wmrnav
