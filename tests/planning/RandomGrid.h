// Random blocked/free bitmaps for the cell-lattice search tests (test_grid_astar,
// test_any_angle_search).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "wmrnav/planning/CellLatticeSearch.h"

namespace wmrnav::test {

struct Grid {
  int w, h;
  std::vector<std::uint8_t> b;
  bool blocked(int x, int y) const { return x < 0 || y < 0 || x >= w || y >= h || b[y * w + x]; }
};

inline Grid randomGrid(int w, int h, double density, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution bd(density);
  Grid g{w, h, std::vector<std::uint8_t>(std::size_t(w) * h)};
  for (auto& c : g.b) c = bd(rng) ? 1 : 0;
  return g;
}

inline GridCell randomFree(const Grid& g, std::mt19937& rng) {
  std::uniform_int_distribution<int> ux(0, g.w - 1), uy(0, g.h - 1);
  for (;;) {
    GridCell c{ux(rng), uy(rng)};
    if (!g.blocked(c.x, c.y)) return c;
  }
}

}  // namespace wmrnav::test
