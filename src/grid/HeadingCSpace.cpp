#include "wmrnav/grid/HeadingCSpace.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "HeadingCSpaceImpl.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {

using namespace cspace_detail;

HeadingCSpace::HeadingCSpace(const Scene& scene, std::shared_ptr<const CollisionWorld> world,
                             const Lattice& lattice, int headings, std::size_t maxBytes)
    : HeadingCSpace(scene, std::move(world), lattice, headings, [maxBytes] {
        Options o;
        o.maxBytes = maxBytes;
        return o;
      }()) {}

HeadingCSpace::HeadingCSpace(const Scene& scene, std::shared_ptr<const CollisionWorld> world,
                             const Lattice& lattice, int headings, const Options& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (!world) throw InvalidArgument("HeadingCSpace: null collision world");
  if (lattice.width <= 0 || lattice.height <= 0 || !(lattice.resolution > 0.0))
    throw InvalidArgument("HeadingCSpace: empty lattice (" + std::to_string(lattice.width) + " x " +
                          std::to_string(lattice.height) + " cells)");
  m.hs = HeadingSet(headings);  // throws for headings not 8/16/32
  m.lat = lattice;
  m.world = std::move(world);
  m.maxBytes = options.maxBytes;
  m.obstacles = scene.obstacles;
  m.grid = scene.grid;
  const double r = lattice.resolution;
  const Polygon& fp = m.world->footprint();
  // Exact case: point robot, grid only, lattice cells = grid cells.
  if (m.grid && m.obstacles.empty() && fp.empty() &&
      std::abs(m.grid->resolution() - r) <= 1e-9 * r) {
    const double fx = (lattice.origin.x() - m.grid->origin().x()) / r;
    const double fy = (lattice.origin.y() - m.grid->origin().y()) / r;
    m.exact = std::abs(fx - std::round(fx)) < 1e-6 && std::abs(fy - std::round(fy)) < 1e-6;
  }
  if (options.rasterSubdivision < 0 || options.rasterSubdivision > 16)
    throw InvalidArgument("HeadingCSpace: rasterSubdivision must be 0 (auto) .. 16, got " +
                          std::to_string(options.rasterSubdivision));
  if (m.exact) {
    m.k = 1;
  } else if (options.rasterSubdivision > 0) {
    m.k = options.rasterSubdivision;
  } else {
    // Automatic: the finest raster (up to 4 per lattice cell, cells >= 2 cm) whose padded size
    // stays within autoRasterCells, so build() stays a few ms. Finer rasters halve the uncertain
    // band per doubling (fewer exact checks, each 20-70 us) at a few tens of ns per lookup.
    const double reach = m.world->circumscribedRadius() + 5.0 * r;
    m.k = 1;
    for (int k = 4; k >= 2; --k) {
      const double padEst = std::ceil(reach * k / r) + 2.0;
      const double cells =
          (double(lattice.width) * k + 2.0 * padEst) * (double(lattice.height) * k + 2.0 * padEst);
      const double budget = options.autoRasterCells > 0 ? double(options.autoRasterCells)
                            : m.grid                    ? double(1u << 20)
                                                        : double(6u << 20);
      if (r / k >= 0.02 && cells <= budget) {
        m.k = k;
        break;
      }
    }
  }
  m.preparePieces(fp);
  // Grid-only scene: Uncertain verdicts are first decided against the grid cells themselves.
  m.gridExact = m.grid && m.obstacles.empty() && !m.exact;
  const bool autoK = !m.exact && options.rasterSubdivision == 0;
  double maxStep = 0.0;
  for (int h = 0; h < m.hs.size(); ++h) maxStep = std::max(maxStep, m.hs.length(h));
  m.tilesW = (lattice.width + kTile - 1) / kTile;
  m.tilesH = (lattice.height + kTile - 1) / kTile;
  double rwD = 0.0, rhD = 0.0, total = 0.0;
  for (;; --m.k) {
    m.s = r / m.k;
    // Every mask lies within R + the longest step (+ the turn bulge, <= 1/4 cell, and the
    // rasterisation's one cell) of the lattice cell's centre.
    m.pad = static_cast<int>(std::ceil(0.5 * m.k + (m.fpRadius + maxStep * r) / m.s + 2.0)) + 1;
    rwD = double(lattice.width) * m.k + 2.0 * m.pad;
    rhD = double(lattice.height) * m.k + 2.0 * m.pad;
    // Worst case: both summed-area tables, the chunk directory and every chunk. 16-bit tables
    // unless a mask box could hold 2^16 cells (decided from the masks in build(); here the
    // bound from the pad).
    const double box = 2.0 * m.pad + m.k;
    const bool wideBound = rwD >= 65535.0 || box * box >= 65535.0;
    const double layers = (rwD + 1.0) * (rhD + 1.0) * (wideBound ? 8.0 : 4.0);
    const double dir = double(m.tilesW) * m.tilesH * (sizeof(void*) + 4.0);
    const double cache = double(m.tilesW) * m.tilesH * double(m.chunkBytes());
    total = layers + dir + cache;
    const bool fits = rwD * rhD < 4.0e9 && total <= double(m.maxBytes);
    if (fits || !autoK || m.k == 1) break;  // the automatic choice gives way to maxBytes
  }
  if (rwD * rhD >= 4.0e9 || total > double(m.maxBytes))
    throw InvalidArgument("HeadingCSpace: a " + std::to_string(lattice.width) + " x " +
                          std::to_string(lattice.height) + " lattice with " +
                          std::to_string(headings) + " headings needs up to " +
                          std::to_string(static_cast<long long>(total / 1048576.0)) +
                          " MiB (raster " + std::to_string(static_cast<long long>(rwD)) + " x " +
                          std::to_string(static_cast<long long>(rhD)) +
                          "), more than maxBytes = " + std::to_string(m.maxBytes) +
                          " bytes; use a coarser lattice or raise maxBytes");
  m.rw = static_cast<int>(rwD);
  m.rh = static_cast<int>(rhD);
  m.rorigin = lattice.origin - V2(m.pad * m.s, m.pad * m.s);
  m.chunks.resize(std::size_t(m.tilesW) * m.tilesH);
  m.chunkGen.assign(m.chunks.size(), 0);
}

HeadingCSpace::~HeadingCSpace() = default;
HeadingCSpace::HeadingCSpace(HeadingCSpace&&) noexcept = default;
HeadingCSpace& HeadingCSpace::operator=(HeadingCSpace&&) noexcept = default;

bool HeadingCSpace::build(const std::function<bool()>& terminate) {
  Impl& m = *impl_;
  if (m.phase == 3) return true;
  const double t0 = cpuNow();
  const bool done = m.step(terminate);
  m.buildCpu += cpuNow() - t0;
  return done;
}

bool HeadingCSpace::built() const { return impl_->phase == 3; }
double HeadingCSpace::buildSeconds() const { return impl_->buildCpu; }
const Lattice& HeadingCSpace::lattice() const { return impl_->lat; }
const HeadingSet& HeadingCSpace::headings() const { return impl_->hs; }
const CollisionWorld& HeadingCSpace::world() const { return *impl_->world; }
int HeadingCSpace::rasterSubdivision() const { return impl_->k; }

bool HeadingCSpace::translationLayersFree(const Pose2& a, const Pose2& b) const {
  const Impl& m = *impl_;
  if (m.phase != 3) throw InvalidArgument("HeadingCSpace::translationLayersFree: build() first");
  const double cs = std::cos(a.yaw), sn = std::sin(a.yaw);
  const V2 pa = (V2(a.x, a.y) - m.rorigin) / m.s, pb = (V2(b.x, b.y) - m.rorigin) / m.s;
  std::vector<V2> sweep;
  std::vector<Run> runs;
  for (const auto& piece : m.pieces) {
    sweep.clear();
    for (const V2& p : piece) {
      const V2 r = V2(cs * p.x() - sn * p.y(), sn * p.x() + cs * p.y()) / m.s;
      sweep.push_back(pa + r);
      sweep.push_back(pb + r);
    }
    runs.clear();
    rasterConvex(hullOf(sweep), kMargin / m.s, runs);
    for (const Run& r : runs) {
      if (r.y < 0 || r.y >= m.rh || r.x0 < 0 || r.x1 >= m.rw) return false;
      if (m.satT.anyRect(r.x0, r.x1, r.y, r.y)) return false;
    }
  }
  return true;
}

std::vector<std::uint8_t> HeadingCSpace::obstacleBitmap() const {
  const Impl& m = *impl_;
  if (m.phase != 3) throw InvalidArgument("HeadingCSpace::obstacleBitmap: build() first");
  std::vector<std::uint8_t> out(m.lat.cellCount(), 0);
  // Lattice cell (x, y) covers raster cells k x + pad .. k x + pad + k - 1 (and the same in y).
  for (int y = 0; y < m.lat.height; ++y)
    for (int x = 0; x < m.lat.width; ++x)
      out[m.lat.index(x, y)] =
          m.satT.anyRect(m.bx(x), m.bx(x) + m.k - 1, m.by(y), m.by(y) + m.k - 1) ? 1 : 0;
  return out;
}
std::vector<std::uint8_t> HeadingCSpace::obstacleRaster(int& width, int& height, double& cell,
                                                        double& offset) const {
  const Impl& m = *impl_;
  if (m.phase != 3) throw InvalidArgument("HeadingCSpace::obstacleRaster: build() first");
  width = m.rw;
  height = m.rh;
  cell = m.s;
  offset = m.pad + 0.5 * (m.k - 1);  // lattice cell 0 = raster cells pad .. pad + k - 1
  std::vector<std::uint8_t> out(std::size_t(m.rw) * m.rh, 0);
  for (int v = 0; v < m.rh; ++v)
    for (int u = 0; u < m.rw; ++u)
      out[std::size_t(v) * m.rw + u] = m.satT.anyRect(u, u, v, v) ? 1 : 0;
  return out;
}
bool HeadingCSpace::exact() const { return impl_->exact; }

namespace {
void requireBuilt(bool b) {
  if (!b) throw InvalidArgument("HeadingCSpace: query before build() completed");
}
}  // namespace

HeadingCSpace::Class HeadingCSpace::poseClass(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 3);
  if (!m.lat.inside(x, y)) return Class::Blocked;
  return m.poseLayer(x, y, h);
}

HeadingCSpace::Class HeadingCSpace::moveClass(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 3);
  return m.moveLayer(x, y, h);
}

HeadingCSpace::Class HeadingCSpace::turnClass(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 3);
  return m.turnLayer(x, y, h);
}

namespace {
// The one decision order for an Uncertain pose, move or turn: the per-query cache entry, then
// the grid's own cells (grid-only scenes), then the exact FCL check; the verdict is cached.
// gridVerdict returns <0 free, >0 blocked, 0 undecided.
template <class GridVerdict, class ExactFree>
bool decideUncertain(std::uint16_t& entry, std::uint16_t knownBit, std::uint16_t okBit,
                     bool gridExact, std::uint64_t& gridDecided, std::uint64_t& checks,
                     GridVerdict gridVerdict, ExactFree exactFree) {
  if (entry & knownBit) return (entry & okBit) != 0;
  const int g = gridExact ? gridVerdict() : 0;
  bool ok;
  if (g != 0) {
    ++gridDecided;
    ok = g < 0;
  } else {
    ++checks;
    ok = exactFree();
  }
  entry |= knownBit | (ok ? okBit : 0);
  return ok;
}
}  // namespace

bool HeadingCSpace::poseFree(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 3);
  if (!m.lat.inside(x, y)) return false;
  const Class c = m.poseLayer(x, y, h);
  if (c != Class::Uncertain) return c == Class::Free;
  return decideUncertain(
      m.entry(x, y, h), kPoseKnown, kPoseOk, m.gridExact, m.gridDecided, m.checks,
      [&] { return m.gridPose(x, y, h); }, [&] { return !m.world->inCollision(m.pose(x, y, h)); });
}

bool HeadingCSpace::moveFree(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 3);
  const Class c = m.moveLayer(x, y, h);
  if (c != Class::Uncertain) return c == Class::Free;
  return decideUncertain(
      m.entry(x, y, h), kMoveKnown, kMoveOk, m.gridExact, m.gridDecided, m.checks,
      [&] { return m.gridMove(x, y, h); },
      [&] {
        return !m.world->motionInCollision(m.pose(x, y, h),
                                           m.pose(x + m.hs.dx(h), y + m.hs.dy(h), h));
      });
}

bool HeadingCSpace::turnFree(int x, int y, int h) {
  Impl& m = *impl_;
  requireBuilt(m.phase == 3);
  const Class c = m.turnLayer(x, y, h);
  if (c != Class::Uncertain) return c == Class::Free;
  return decideUncertain(
      m.entry(x, y, h), kTurnKnown, kTurnOk, m.gridExact, m.gridDecided, m.checks,
      [&] { return m.gridTurn(x, y, h); },
      [&] { return !m.world->motionInCollision(m.pose(x, y, h), m.pose(x, y, m.hs.next(h))); });
}

void HeadingCSpace::clearCaches() {
  Impl& m = *impl_;
  if (++m.gen == 0) {  // wrapped: make every chunk stale explicitly
    std::fill(m.chunkGen.begin(), m.chunkGen.end(), 0);
    m.gen = 1;
  }
  m.checks = 0;
  m.gridDecided = 0;
}

std::uint64_t HeadingCSpace::exactChecks() const { return impl_->checks; }
std::uint64_t HeadingCSpace::gridDecisions() const { return impl_->gridDecided; }
bool HeadingCSpace::gridClassifier() const { return impl_->gridExact; }

std::size_t HeadingCSpace::memoryBytes() const {
  const Impl& m = *impl_;
  std::size_t b = m.satT.bytes() + m.satI.bytes();
  b += (m.tRuns.capacity() + m.iRuns.capacity()) * sizeof(Run);
  b += m.chunks.size() * sizeof(void*) + m.chunkGen.size() * sizeof(std::uint32_t);
  b += m.chunkCount * m.chunkBytes();
  for (const auto* set : {&m.poseMask, &m.coreMask, &m.moveMask, &m.turnMask})
    for (const auto& mk : *set) b += mk.runs.capacity() * sizeof(Run);
  return b;
}

}  // namespace wmrnav
