// The robot's known map as a configuration-space bitmap for DStarLite: a lattice of cells over
// the scene bounds, a cell blocked when its centre lies within `inflation` of an obstacle
// (footprint circumscribed radius + safety margin, so every heading is free in a free cell), or
// outside the bounds. Layers: static (initial map + revealed obstacles, permanent) and a
// temporary layer for predicted obstacle discs (cleared and re-drawn at each replan).
// Changes are reported as lists of cells whose blocked state flipped, which DStarLite consumes.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "wmrnav/navigation/DStarLite.h"
#include "wmrnav/scene/Polygon.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

class KnownMap {
 public:
  /// resolution [m]; inflation [m] >= 0. The scene's polygons and grid are rasterised exactly:
  /// a cell is blocked when dist(centre, obstacle) < inflation (or the centre is inside).
  KnownMap(const Scene& scene, double resolution, double inflation);

  int width() const { return w_; }
  int height() const { return h_; }
  double resolution() const { return res_; }
  double inflation() const { return inflation_; }
  const std::vector<std::uint8_t>& blocked() const { return blocked_; }
  bool isBlocked(int x, int y) const;

  DStarLite::Cell cellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d centre(int x, int y) const;

  /// Adds a static obstacle (revealed by the sensor). Returns the cells that became blocked.
  std::vector<DStarLite::Cell> addObstacle(const Polygon& p);
  /// Replaces the temporary discs (centre, radius: blocked where dist < radius + inflation).
  /// Returns the cells whose blocked state changed.
  std::vector<DStarLite::Cell> setTemporaryDiscs(
      const std::vector<std::pair<Eigen::Vector2d, double>>& discs);

  /// The straight segment a-b stays in free cells (sampled at res / 4).
  bool segmentFree(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

 private:
  void rasterisePolygon(const Polygon& p, std::vector<DStarLite::Cell>* changed);
  void refresh(int i, std::vector<DStarLite::Cell>* changed);

  int w_ = 0, h_ = 0;
  double res_ = 0.1, inflation_ = 0.0;
  double x0_ = 0.0, y0_ = 0.0;
  std::vector<std::uint8_t> static_, temp_, blocked_;
  std::vector<int> tempCells_;
};

}  // namespace wmrnav
