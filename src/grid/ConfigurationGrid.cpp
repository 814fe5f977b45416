#include "wmrnav/grid/ConfigurationGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/grid/DistanceField.h"

namespace wmrnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

double headingOf(int d) { return wrapAngle(d * (kPi / 4.0)); }

// "No seed" is a large finite value, which keeps the lower-envelope arithmetic finite
// (squaredDistanceTransform1D, DistanceField.h).
constexpr double kFar = 1e18;

// Euclidean distance (cells) from every cell to the nearest seed cell, row-major w x h.
template <class T>
struct NoInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = NoInitAllocator<U>;
  };
  NoInitAllocator() = default;
  template <class U>
  NoInitAllocator(const NoInitAllocator<U>&) {}
  template <class U>
  void construct(U*) noexcept {}  // default-construction leaves the value uninitialised
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};
using DistanceRaster = std::vector<double, NoInitAllocator<double>>;

DistanceRaster distanceTransform(const std::vector<std::uint8_t>& seed, int w, int h,
                                 const std::function<void()>& poll) {
  // Uninitialised, then filled row by row under the poll: a zero-initialised vector would touch
  // 8 bytes per cell before the first poll (tens of ms on a 2048^2 map).
  std::vector<double, NoInitAllocator<double>> g(seed.size());
  for (int y = 0; y < h; ++y) {
    poll();
    for (std::size_t i = std::size_t(y) * w, e = i + w; i < e; ++i) g[i] = seed[i] ? 0.0 : kFar;
  }
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int x = 0; x < w; ++x) {  // columns
    poll();
    for (int y = 0; y < h; ++y) f[y] = g[std::size_t(y) * w + x];
    squaredDistanceTransform1D(f.data(), h, d.data(), v.data(), z.data());
    for (int y = 0; y < h; ++y) g[std::size_t(y) * w + x] = d[y];
  }
  for (int y = 0; y < h; ++y) {  // rows
    poll();
    double* row = &g[std::size_t(y) * w];
    std::copy(row, row + w, f.begin());
    squaredDistanceTransform1D(f.data(), w, d.data(), v.data(), z.data());
    for (int x = 0; x < w; ++x) row[x] = d[x] >= kFar * 0.5 ? kInf : std::sqrt(d[x]);
  }
  return g;
}

}  // namespace

ConfigurationGrid::ConfigurationGrid(const Scene& scene,
                                     std::shared_ptr<const CollisionWorld> world,
                                     const Lattice& lattice, const std::function<bool()>& terminate)
    : lattice_(lattice), world_(std::move(world)) {
  const std::function<void()> poll = [&terminate] {
    if (terminate && terminate()) throw Cancelled();
  };
  if (!world_) throw InvalidArgument("ConfigurationGrid: null collision world");
  if (lattice_.width <= 0 || lattice_.height <= 0 || !(lattice_.resolution > 0.0))
    throw InvalidArgument("ConfigurationGrid: empty lattice");
  const std::size_t n = lattice_.cellCount();
  cls_.assign(n, static_cast<std::uint8_t>(CellClass::Uncertain));
  const double res = lattice_.resolution;
  const double rCirc = world_->circumscribedRadius();
  const double rIn = world_->inscribedRadius();
  const OccupancyGrid* grid = scene.grid ? &*scene.grid : nullptr;

  // Exact case: point robot, grid only, lattice cells = grid cells.
  bool aligned = false;
  int offX = 0, offY = 0;
  if (grid && scene.obstacles.empty() && rCirc == 0.0 &&
      std::abs(grid->resolution() - res) <= 1e-9 * res) {
    const double fx = (lattice_.origin.x() - grid->origin().x()) / res;
    const double fy = (lattice_.origin.y() - grid->origin().y()) / res;
    aligned = std::abs(fx - std::round(fx)) < 1e-6 && std::abs(fy - std::round(fy)) < 1e-6;
    offX = static_cast<int>(std::lround(fx));
    offY = static_cast<int>(std::lround(fy));
  }
  if (aligned) {
    for (int y = 0; y < lattice_.height; ++y)
      for (int x = 0; x < lattice_.width; ++x)
        cls_[lattice_.index(x, y)] = static_cast<std::uint8_t>(
            grid->blocked(x + offX, y + offY) ? CellClass::Blocked : CellClass::Free);
  } else {
    // Rasterise on the lattice padded by M cells, far enough that obstacles beyond the pad
    // cannot matter for the Free threshold.
    const double halfDiag = res * std::sqrt(0.5);
    // A footprint wider than the lattice itself (or a huge margin) would need a pad of billions
    // of cells (issue 15: int overflow, then SIGSEGV). Then no cell can be proven Free from the
    // rasterised neighbourhood anyway: use a minimal pad and classify nothing Free (sound: the
    // Uncertain cells get exact checks; Blocked only shrinks with a smaller pad).
    const double mWanted = std::ceil((rCirc + 3.0 * halfDiag) / res) + 2.0;
    const bool freeProvable =
        std::isfinite(mWanted) && mWanted <= double(std::max(lattice_.width, lattice_.height)) &&
        (double(lattice_.width) + 2.0 * mWanted) * (double(lattice_.height) + 2.0 * mWanted) <=
            double(kMaxPaddedCells);
    const int m = freeProvable ? static_cast<int>(mWanted) : 2;
    const int pw = lattice_.width + 2 * m, ph = lattice_.height + 2 * m;
    std::vector<std::uint8_t> touched(std::size_t(pw) * ph, 0), inside(touched.size(), 0);
    auto centre = [&](int px, int py) {
      return Eigen::Vector2d(lattice_.origin.x() + (px - m + 0.5) * res,
                             lattice_.origin.y() + (py - m + 0.5) * res);
    };
    if (grid) {
      const double gr = grid->resolution();
      const double gox = grid->origin().x(), goy = grid->origin().y();
      const bool outsideBlocked = grid->unknownIsOccupied();
      const double eps = 1e-9;
      for (int py = 0; py < ph; ++py) {
        poll();
        for (int px = 0; px < pw; ++px) {
          const Eigen::Vector2d c = centre(px, py);
          // Grid cells overlapping this lattice square with positive area.
          const int gx0 = static_cast<int>(std::floor((c.x() - res / 2 - gox) / gr + eps));
          const int gx1 = static_cast<int>(std::ceil((c.x() + res / 2 - gox) / gr - eps)) - 1;
          const int gy0 = static_cast<int>(std::floor((c.y() - res / 2 - goy) / gr + eps));
          const int gy1 = static_cast<int>(std::ceil((c.y() + res / 2 - goy) / gr - eps)) - 1;
          bool t = false;
          for (int gy = gy0; gy <= gy1 && !t; ++gy)
            for (int gx = gx0; gx <= gx1 && !t; ++gx)
              t = grid->inside(gx, gy) ? grid->blocked(gx, gy) : outsideBlocked;
          const std::size_t i = std::size_t(py) * pw + px;
          touched[i] = t;
          const int cx = static_cast<int>(std::floor((c.x() - gox) / gr));
          const int cy = static_cast<int>(std::floor((c.y() - goy) / gr));
          inside[i] = grid->inside(cx, cy) ? grid->blocked(cx, cy) : outsideBlocked;
        }
      }
    }
    for (const Polygon& poly : scene.obstacles) {
      const Bounds b = poly.bounds();
      const int px0 =
          std::max(0, int(std::floor((b.xmin - halfDiag - lattice_.origin.x()) / res)) + m);
      const int px1 =
          std::min(pw - 1, int(std::floor((b.xmax + halfDiag - lattice_.origin.x()) / res)) + m);
      const int py0 =
          std::max(0, int(std::floor((b.ymin - halfDiag - lattice_.origin.y()) / res)) + m);
      const int py1 =
          std::min(ph - 1, int(std::floor((b.ymax + halfDiag - lattice_.origin.y()) / res)) + m);
      for (int py = py0; py <= py1; ++py) {
        poll();
        for (int px = px0; px <= px1; ++px) {
          const std::size_t i = std::size_t(py) * pw + px;
          if (touched[i] && inside[i]) continue;
          const Eigen::Vector2d c = centre(px, py);
          const bool in = poly.contains(c);
          // The disc of radius halfDiag covers the cell square: a superset of "touches".
          if (in || poly.boundaryDistance(c) <= halfDiag * (1.0 + 1e-9)) touched[i] = 1;
          if (in) inside[i] = 1;
        }
      }
    }
    const DistanceRaster dT = distanceTransform(touched, pw, ph, poll);
    const DistanceRaster dI = distanceTransform(inside, pw, ph, poll);
    for (int y = 0; y < lattice_.height; ++y)
      for (int x = 0; x < lattice_.width; ++x) {
        const std::size_t pi = std::size_t(y + m) * pw + (x + m);
        const double lower = dT[pi] * res - halfDiag;
        const double upper = dI[pi] * res;
        CellClass c = CellClass::Uncertain;
        if (inside[pi] || upper < rIn)
          c = CellClass::Blocked;
        else if (freeProvable && lower > rCirc + 2.0 * halfDiag * (1.0 + 1e-9))
          c = CellClass::Free;
        cls_[lattice_.index(x, y)] = static_cast<std::uint8_t>(c);
      }
  }
  blocked_.resize(n);
  uncertain_ = 0;
  for (std::size_t i = 0; i < n; ++i) {
    blocked_[i] = cls_[i] == static_cast<std::uint8_t>(CellClass::Blocked);
    uncertain_ += cls_[i] == static_cast<std::uint8_t>(CellClass::Uncertain);
  }
  moveKnown_.assign(n, 0);
  moveOk_.assign(n, 0);
  rotKnown_.assign(n, 0);
  rotOk_.assign(n, 0);
}

void ConfigurationGrid::clearCaches() {
  std::fill(moveKnown_.begin(), moveKnown_.end(), 0);
  std::fill(rotKnown_.begin(), rotKnown_.end(), 0);
  checks_ = 0;
}

std::size_t ConfigurationGrid::count(CellClass c) const {
  return static_cast<std::size_t>(
      std::count(cls_.begin(), cls_.end(), static_cast<std::uint8_t>(c)));
}

Pose2 ConfigurationGrid::pose(int x, int y, int dir) const {
  const Eigen::Vector2d c = lattice_.centre(x, y);
  return {c.x(), c.y(), headingOf(dir)};
}

bool ConfigurationGrid::moveFree(int x, int y, int dir) {
  const int nx = x + kDx[dir], ny = y + kDy[dir];
  if (!lattice_.inside(x, y) || !lattice_.inside(nx, ny)) return false;
  const std::size_t i = lattice_.index(x, y), j = lattice_.index(nx, ny);
  const auto a = static_cast<CellClass>(cls_[i]), b = static_cast<CellClass>(cls_[j]);
  if (a == CellClass::Blocked || b == CellClass::Blocked) return false;
  if (a == CellClass::Free && b == CellClass::Free) return true;
  const std::uint8_t bit = static_cast<std::uint8_t>(1u << dir);
  if (moveKnown_[i] & bit) return (moveOk_[i] & bit) != 0;
  ++checks_;
  const bool ok = !world_->motionInCollision(pose(x, y, dir), pose(nx, ny, dir));
  moveKnown_[i] |= bit;
  if (ok) moveOk_[i] |= bit;
  return ok;
}

bool ConfigurationGrid::sectorFree(std::size_t i, int x, int y, int k) {
  const std::uint8_t bit = static_cast<std::uint8_t>(1u << k);
  if (rotKnown_[i] & bit) return (rotOk_[i] & bit) != 0;
  ++checks_;
  const bool ok = !world_->motionInCollision(pose(x, y, k), pose(x, y, (k + 1) & 7));
  rotKnown_[i] |= bit;
  if (ok) rotOk_[i] |= bit;
  return ok;
}

bool ConfigurationGrid::rotationFree(int x, int y, int fromDir, int toDir) {
  if (!lattice_.inside(x, y)) return false;
  const std::size_t i = lattice_.index(x, y);
  const auto c = static_cast<CellClass>(cls_[i]);
  if (c == CellClass::Blocked) return false;
  if (c == CellClass::Free || fromDir == toDir) return true;
  int steps = ((toDir - fromDir) % 8 + 8) % 8;  // CCW steps 0..7
  if (steps <= 4) {  // CCW, including the half turn (Pose2 interpolate turns CCW at +-pi)
    for (int s = 0; s < steps; ++s)
      if (!sectorFree(i, x, y, (fromDir + s) & 7)) return false;
  } else {  // CW through sectors fromDir-1 .. toDir
    for (int s = 1; s <= 8 - steps; ++s)
      if (!sectorFree(i, x, y, (fromDir - s + 8) & 7)) return false;
  }
  return true;
}

}  // namespace wmrnav
