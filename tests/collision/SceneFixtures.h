// Programmatic scenes for the collision tests, each with its reference regions.
#pragma once

#include <random>

#include "Reference.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav::test {

using ref::P;

inline Polygon toPolygon(const std::vector<P>& v) { return Polygon(v); }

/// Star-shaped (generally non-convex) polygon around c, CCW.
inline std::vector<P> randomStar(std::mt19937_64& rng, const P& c, double rmin, double rmax,
                                 int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Stratified angles keep every gap below pi, so c sees all vertices (simple, fan-able).
  std::vector<P> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * (i + 0.9 * u(rng)) / n;
    const double r = rmin + (rmax - rmin) * u(rng);
    out.push_back(c + r * P(std::cos(a), std::sin(a)));
  }
  return out;
}

/// Convex polygon: n points at sorted random angles on a rotated ellipse, CCW.
inline std::vector<P> randomConvex(std::mt19937_64& rng, const P& c, double a, double b, int n) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double rot = 2 * kPi * u(rng);
  std::vector<double> ang(n);
  for (auto& t : ang) t = 2 * kPi * u(rng);
  std::sort(ang.begin(), ang.end());
  ang.erase(std::unique(ang.begin(), ang.end()), ang.end());
  std::vector<P> out;
  for (double t : ang) {
    const P e(a * std::cos(t), b * std::sin(t));
    out.push_back(c + P(std::cos(rot) * e.x() - std::sin(rot) * e.y(),
                        std::sin(rot) * e.x() + std::cos(rot) * e.y()));
  }
  return out;
}

inline std::vector<P> rotatedRect(const P& c, double lx, double ly, double yaw) {
  const Pose2 p(c.x(), c.y(), yaw);
  return {p.transform({-lx / 2, -ly / 2}), p.transform({lx / 2, -ly / 2}),
          p.transform({lx / 2, ly / 2}), p.transform({-lx / 2, ly / 2})};
}

struct RefScene {
  Scene scene;
  std::vector<ref::Region> obstacles;  // world frame
  ref::Region footprint;               // robot frame; outline {(0,0)} for a point robot
};

/// Non-convex L-shaped footprint (two rectangles), reference point inside.
inline ref::Region lFootprint() {
  ref::Region r;
  r.outline = {{-0.5, -0.3}, {0.7, -0.3}, {0.7, 0.1}, {0.0, 0.1}, {0.0, 0.45}, {-0.5, 0.45}};
  r.pieces = {{{-0.5, -0.3}, {0.7, -0.3}, {0.7, 0.1}, {-0.5, 0.1}},
              {{-0.5, 0.1}, {0.0, 0.1}, {0.0, 0.45}, {-0.5, 0.45}}};
  return r;
}

/// Polygon scene: convex, rectangular and star-shaped obstacles in [0, 20] x [0, 15].
inline RefScene polygonScene(std::uint64_t seed, const ref::Region& footprint) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 20.0), uy(0.0, 15.0), u(0.0, 1.0);
  RefScene rs;
  rs.scene.bounds = Bounds(0, 0, 20, 15);
  for (int i = 0; i < 40; ++i) {
    const P c(ux(rng), uy(rng));
    ref::Region r;
    if (i % 4 == 0) {
      r = ref::convexRegion(rotatedRect(c, 0.2 + 2 * u(rng), 0.2 + 2 * u(rng), 2 * kPi * u(rng)));
    } else if (i % 4 == 1) {
      r.outline = randomStar(rng, c, 0.3, 1.5, 5 + static_cast<int>(12 * u(rng)));
      r.pieces = ref::fan(r.outline, c);
    } else {
      r = ref::convexRegion(randomConvex(rng, c, 0.2 + 1.2 * u(rng), 0.2 + 1.2 * u(rng),
                                         3 + static_cast<int>(30 * u(rng))));
    }
    rs.scene.obstacles.push_back(toPolygon(r.outline));
    rs.obstacles.push_back(std::move(r));
  }
  rs.footprint = footprint;
  if (footprint.outline.size() > 1) rs.scene.robot.footprint = toPolygon(footprint.outline);
  return rs;
}

/// Grid scene: 60 x 40 cells of 0.25 m at origin (-3, 2), ~12% occupied, ~4% unknown.
/// The reference gets the blocked cells as squares and, when beyond-the-map is blocked, a
/// frame of huge rectangles around the grid.
inline RefScene gridScene(std::uint64_t seed, bool unknownIsOccupied,
                          const ref::Region& footprint) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OccupancyGrid g(60, 40, 0.25, {-3.0, 2.0});
  g.setUnknownIsOccupied(unknownIsOccupied);
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      const double r = u(rng);
      g.set(x, y,
            r < 0.12 ? CellState::Occupied : (r < 0.16 ? CellState::Unknown : CellState::Free));
    }
  RefScene rs;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (g.blocked(x, y)) rs.obstacles.push_back(ref::convexRegion(ref::cellSquare(g, x, y)));
  const Bounds b = g.bounds();
  if (unknownIsOccupied) {
    const double T = 1000.0;
    rs.obstacles.push_back(ref::convexRegion({{b.xmin - T, b.ymin - T},
                                              {b.xmin, b.ymin - T},
                                              {b.xmin, b.ymax + T},
                                              {b.xmin - T, b.ymax + T}}));
    rs.obstacles.push_back(ref::convexRegion({{b.xmax, b.ymin - T},
                                              {b.xmax + T, b.ymin - T},
                                              {b.xmax + T, b.ymax + T},
                                              {b.xmax, b.ymax + T}}));
    rs.obstacles.push_back(ref::convexRegion(
        {{b.xmin, b.ymin - T}, {b.xmax, b.ymin - T}, {b.xmax, b.ymin}, {b.xmin, b.ymin}}));
    rs.obstacles.push_back(ref::convexRegion(
        {{b.xmin, b.ymax}, {b.xmax, b.ymax}, {b.xmax, b.ymax + T}, {b.xmin, b.ymax + T}}));
  }
  rs.scene.bounds = b;
  rs.scene.grid = std::move(g);
  rs.footprint = footprint;
  if (footprint.outline.size() > 1) rs.scene.robot.footprint = toPolygon(footprint.outline);
  return rs;
}

inline ref::Region pointFootprint() {
  ref::Region r;
  r.outline = {P(0, 0)};
  return r;
}

inline ref::Region rectFootprint(double lx, double ly, double cx, double cy) {
  return ref::convexRegion({{cx - lx / 2, cy - ly / 2},
                            {cx + lx / 2, cy - ly / 2},
                            {cx + lx / 2, cy + ly / 2},
                            {cx - lx / 2, cy + ly / 2}});
}

}  // namespace wmrnav::test
