#include "wmrnav/collision/ConvexDecomposition.h"

#include <algorithm>
#include <list>
#include <string>

#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

using Point = Polygon::Point;

double cross(const Point& a, const Point& b, const Point& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Closed triangle test (boundary counts), for CCW triangles.
bool inTriangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

// CCW vertex list with consecutive duplicates removed.
std::vector<Point> preparedVertices(const Polygon& polygon) {
  if (const auto why = polygon.invalidReason(); !why.empty())
    throw GeometryError("convex decomposition: " + why);
  Polygon p = polygon;
  p.normalise();
  if (p.size() < 3) throw GeometryError("convex decomposition: polygon has fewer than 3 vertices");
  return p.vertices();
}

// Ear clipping over vertex indices; returns index triples (CCW).
std::vector<std::vector<int>> earClip(const std::vector<Point>& v) {
  std::vector<int> idx(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) idx[i] = static_cast<int>(i);
  std::vector<std::vector<int>> tris;
  while (idx.size() > 3) {
    const std::size_t n = idx.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const int a = idx[(i + n - 1) % n], b = idx[i], c = idx[(i + 1) % n];
      if (cross(v[a], v[b], v[c]) <= 0.0) continue;  // reflex or collinear: not an ear
      bool empty = true;
      for (std::size_t k = 0; k < n && empty; ++k) {
        const int q = idx[k];
        if (q == a || q == b || q == c) continue;
        // Vertices coinciding with a corner (touching polygons) do not block the ear.
        if (v[q] == v[a] || v[q] == v[b] || v[q] == v[c]) continue;
        if (inTriangle(v[q], v[a], v[b], v[c])) empty = false;
      }
      if (!empty) continue;
      tris.push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (clipped) continue;
    // No ear: a collinear vertex adds no area and can go; otherwise the polygon is not simple.
    bool removed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const int a = idx[(i + n - 1) % n], b = idx[i], c = idx[(i + 1) % n];
      if (cross(v[a], v[b], v[c]) == 0.0) {
        idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
        removed = true;
        break;
      }
    }
    if (!removed)
      throw GeometryError(
          "convex decomposition: polygon is not simple (ear clipping stalled with " +
          std::to_string(n) + " vertices left)");
  }
  if (idx.size() == 3 && cross(v[idx[0]], v[idx[1]], v[idx[2]]) > 0.0)
    tris.push_back({idx[0], idx[1], idx[2]});
  return tris;
}

bool convexCycle(const std::vector<Point>& v, const std::vector<int>& c) {
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i)
    if (cross(v[c[i]], v[c[(i + 1) % n]], v[c[(i + 2) % n]]) < 0.0) return false;
  return true;
}

// If cycles A and B share an edge (a->b in A, b->a in B), their union as one CCW cycle.
bool mergeCycles(const std::vector<int>& A, const std::vector<int>& B, std::vector<int>& out) {
  const std::size_t na = A.size(), nb = B.size();
  for (std::size_t i = 0; i < na; ++i) {
    const int a = A[i], b = A[(i + 1) % na];
    for (std::size_t j = 0; j < nb; ++j) {
      if (B[j] != b || B[(j + 1) % nb] != a) continue;
      out.clear();
      // A from b round to a, then B from a (exclusive) round to b (exclusive).
      for (std::size_t k = 0; k < na; ++k) out.push_back(A[(i + 1 + k) % na]);
      for (std::size_t k = 2; k < nb; ++k) out.push_back(B[(j + k) % nb]);
      return true;
    }
  }
  return false;
}

Polygon toPolygon(const std::vector<Point>& v, const std::vector<int>& c) {
  std::vector<Point> pts;
  pts.reserve(c.size());
  for (int i : c) pts.push_back(v[i]);
  return Polygon(std::move(pts));
}

}  // namespace

std::vector<Polygon> triangulate(const Polygon& polygon) {
  const auto v = preparedVertices(polygon);
  std::vector<Polygon> out;
  for (const auto& t : earClip(v)) out.push_back(toPolygon(v, t));
  return out;
}

std::vector<Polygon> convexDecomposition(const Polygon& polygon) {
  const auto v = preparedVertices(polygon);
  if (Polygon(v).isConvex()) return {Polygon(v)};
  std::vector<std::vector<int>> pieces = earClip(v);
  // Hertel–Mehlhorn: remove diagonals whose removal keeps both sides' union convex.
  std::vector<int> merged;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < pieces.size() && !changed; ++i)
      for (std::size_t j = i + 1; j < pieces.size() && !changed; ++j)
        if (mergeCycles(pieces[i], pieces[j], merged) && convexCycle(v, merged)) {
          pieces[i] = merged;
          pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(j));
          changed = true;
        }
  }
  std::vector<Polygon> out;
  out.reserve(pieces.size());
  for (const auto& c : pieces) out.push_back(toPolygon(v, c));
  return out;
}

std::vector<CellRect> blockedRectangles(const OccupancyGrid& grid) {
  const int w = grid.width(), h = grid.height();
  std::vector<char> used(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  auto free = [&](int x, int y) { return !grid.blocked(x, y) || used[grid.index(x, y)]; };
  std::vector<CellRect> out;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (free(x, y)) continue;
      int x1 = x + 1;
      while (x1 < w && !free(x1, y)) ++x1;
      int y1 = y + 1;
      for (; y1 < h; ++y1) {
        bool full = true;
        for (int k = x; k < x1 && full; ++k) full = !free(k, y1);
        if (!full) break;
      }
      for (int yy = y; yy < y1; ++yy)
        for (int k = x; k < x1; ++k) used[grid.index(k, yy)] = 1;
      out.push_back({x, y, x1, y1});
      x = x1 - 1;
    }
  }
  return out;
}

}  // namespace wmrnav
