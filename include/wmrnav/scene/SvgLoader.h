// Bench-MR polygon environments and robot footprints stored as SVG (real XML parse).
//
// Every <path> element anywhere in the document is read; its `d` may use M/m, L/l, H/h, V/v
// (absolute and relative, implicit line-tos after M/m) and Z/z. translate(tx[,ty]) transforms on
// the path and its ancestors accumulate; any other transform, or a curve/arc command, is a
// ParseError naming the element and its line. World = (x, -y), one SVG unit = 1 m.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "wmrnav/scene/Polygon.h"

namespace wmrnav {

/// One <path> as read: world-frame vertices in file order (duplicates kept) and its XML line.
struct SvgPath {
  std::vector<Eigen::Vector2d> vertices;
  int line = 0;
  std::string id;  ///< the element's id attribute, may be empty
};

/// All paths in document order. Throws ParseError on malformed XML or unsupported content.
std::vector<SvgPath> readSvgPaths(const std::string& path);

/// Obstacles = convex hull of each path's vertices (as Bench-MR), counter-clockwise.
std::vector<Polygon> loadSvgObstacles(const std::string& path);

/// Footprint = the first path, centred by subtracting the mean of its parsed vertices
/// (duplicates included, as Bench-MR), then normalised (closing/consecutive duplicates dropped,
/// counter-clockwise). Vertex order otherwise kept.
Polygon loadSvgFootprint(const std::string& path);

}  // namespace wmrnav
