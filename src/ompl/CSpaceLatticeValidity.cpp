// LatticeValidity on wmrnav's footprint checker (LatticeValidity.h): the per-heading
// configuration space (footprint robot) or the ConfigurationGrid (point robot).
#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>

#include "wmrnav/core/Angle.h"
#include "wmrnav/grid/ConfigurationGrid.h"
#include "wmrnav/grid/DistanceField.h"
#include "wmrnav/grid/HeadingCSpace.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/LatticeValidity.h"
#include "wmrnav/planning/CellLatticeSearch.h"

namespace ob = ompl::base;

namespace wmrnav {
namespace {

class CSpaceLatticeValidity final : public LatticeValidity {
 public:
  CSpaceLatticeValidity(const ob::SpaceInformationPtr& si, const FootprintValidityChecker& fc,
                        const Lattice& lattice, bool se2, int headings, double margin)
      : LatticeValidity(si, lattice, se2, headings), fc_(fc), margin_(margin) {}

  bool fast() const override { return true; }

  bool prepare(const std::function<bool()>& stop) override {
    if (ready_) return true;
    if (!scene_) grow();
    const bool footprint = se2_ && !scene_->robot.isPoint();
    if (headings_ > 0 || footprint) {
      // The per-heading configuration space, built (resumably) under `stop`: the lattice headings
      // on the heading lattice; the 8 directions on the cell lattice (a cell move heads along
      // its direction; rotations are 45 deg sectors).
      if (!cspace_)
        cspace_ = std::make_unique<HeadingCSpace>(*scene_, world_, lattice_,
                                                  headings_ > 0 ? headings_ : 8);
      const bool built = cspace_->build(stop);
      buildSeconds_ = cspace_->buildSeconds();
      ready_ = built;
      return built;
    }
    const auto t0 = std::clock();
    try {
      cgrid_ = std::make_unique<ConfigurationGrid>(*scene_, world_, lattice_, stop);
    } catch (const ConfigurationGrid::Cancelled&) {
      cgrid_.reset();
      buildSeconds_ = double(std::clock() - t0) / CLOCKS_PER_SEC;
      return false;
    }
    buildSeconds_ = double(std::clock() - t0) / CLOCKS_PER_SEC;
    ready_ = true;
    return true;
  }

  const DistanceField* distanceField() override {
    if (!ready_) return nullptr;
    if (field_.empty()) {
      const std::vector<std::uint8_t> blocked =
          cspace_ ? cspace_->obstacleBitmap() : cgrid_->blockedBitmap();
      field_.build(lattice_.width, lattice_.height, blocked.data(), lattice_.resolution, true);
    }
    return &field_;
  }

  std::uint64_t exactChecks() const override {
    return segmentsExact_ + (cspace_  ? cspace_->exactChecks()
                             : cgrid_ ? cgrid_->collisionChecks()
                                      : 0);
  }

  // ---- cell lattice ----
  bool cellUsable(int x, int y) override {
    return lattice_.inside(x, y) &&
           !(cgrid_ && cgrid_->cellClass(x, y) == ConfigurationGrid::CellClass::Blocked);
  }
  std::vector<std::uint8_t> cellBitmap() override {
    // With the configuration space every move asks it (the edge hook): an all-free bitmap.
    if (cgrid_) return cgrid_->blockedBitmap();
    return std::vector<std::uint8_t>(lattice_.cellCount(), 0);
  }
  bool cellBitmapExact() const override { return cgrid_ && cgrid_->exact(); }
  bool cellMove(int x, int y, int d) override {
    if (cspace_) {
      const bool ok = cspace_->moveFree(x, y, d);
      pollExact();
      return ok;
    }
    if (free(x, y) && free(x + griddir::kDx[d], y + griddir::kDy[d])) return true;
    expensive();
    return cgrid_->moveFree(x, y, d);
  }
  bool cellTurn(int x, int y, int dirIn, int dirOut) override {
    if (!se2_ || dirIn == dirOut) return true;
    if (cspace_) {
      const int steps = ((dirOut - dirIn) % 8 + 8) % 8;  // CCW steps; <= 4: CCW (half: CCW)
      bool ok = true;
      if (steps <= 4) {
        for (int k = 0; k < steps && ok; ++k) ok = cspace_->turnFree(x, y, (dirIn + k) & 7);
      } else {
        for (int k = 1; k <= 8 - steps && ok; ++k)
          ok = cspace_->turnFree(x, y, (dirIn - k + 8) & 7);
      }
      pollExact();
      return ok;
    }
    if (free(x, y)) return true;
    expensive();
    return cgrid_->rotationFree(x, y, dirIn, dirOut);
  }
  bool cellTurnYaw(int x, int y, double from, double to) override {
    if (!se2_ || std::abs(angleDiff(to, from)) < 1e-12) return true;
    if (cgrid_ && free(x, y)) return true;
    if (cspace_ && sectorsFree(x, y, from, to)) return true;
    expensive();
    return motion(centre(x, y, from), centre(x, y, to));
  }
  bool cellSegment(int x0, int y0, int x1, int y1) override {
    if (x0 == x1 && y0 == y1) return true;
    int steps = 0;
    const int d = latticeDirection(x1 - x0, y1 - y0, steps);
    if (d >= 0) {  // the chain of lattice moves: the same swept set, table lookups
      for (int k = 0; k < steps; ++k)
        if (!cellMove(x0 + k * griddir::kDx[d], y0 + k * griddir::kDy[d], d)) return false;
      return true;
    }
    const std::uint64_t key = segmentKey(x0, y0, x1, y1);
    auto it = segments_.find(key);
    if (it != segments_.end()) return it->second;
    // The swept set of a translation is the union of its pieces' swept sets: pieces of <= 4
    // cells, each proven free by the distance field (every obstacle point is at least minAlong
    // from the piece and the footprint reaches at most R from it: free beyond R + 1 um), or by
    // the configuration space's obstacle raster, or else by the exact check, which stays cheap
    // on a short piece (a long hull meets many grid boxes).
    const double yaw = segmentYaw(x0, y0, x1, y1);
    const double len = std::hypot(double(x1 - x0), double(y1 - y0));
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / 4.0)));
    const bool df = distanceReady();
    const double reach = fc_.world().circumscribedRadius() + 1e-6;
    const Eigen::Vector2d a = lattice_.centre(x0, y0), b = lattice_.centre(x1, y1);
    // Sphere tracing over the whole segment first (a few lookups in open space, where a path
    // kept off the walls by the clearance cost runs): the pieces it proves need nothing else.
    const double proven = df ? field_.clearPrefix(x0, y0, x1, y1, reach) : 0.0;
    bool ok = true;
    for (int i = 0; i < pieces && ok; ++i) {
      const double t0 = double(i) / pieces, t1 = double(i + 1) / pieces;
      if (t1 <= proven) {
        ++segmentsCertain_;
        continue;
      }
      if (df && field_.minAlong(x0 + t0 * (x1 - x0), y0 + t0 * (y1 - y0), x0 + t1 * (x1 - x0),
                                y0 + t1 * (y1 - y0)) >= reach) {
        ++segmentsCertain_;
        continue;
      }
      const Eigen::Vector2d p = i == 0 ? a : a + t0 * (b - a);
      const Eigen::Vector2d q = i + 1 == pieces ? b : a + t1 * (b - a);
      const Pose2 pp(p.x(), p.y(), yaw), pq(q.x(), q.y(), yaw);
      // The configuration space's obstacle raster: the piece's swept hulls meet no T cell.
      if (cspace_ && cspace_->translationLayersFree(pp, pq)) {
        ++segmentsCertain_;
        continue;
      }
      expensive();
      ++segmentsExact_;
      ok = !fc_.world().motionInCollision(pp, pq);
    }
    segments_.emplace(key, ok);
    return ok;
  }

  // ---- heading lattice ----
  bool headingCellUsable(int x, int y) override {
    if (!lattice_.inside(x, y)) return false;
    for (int h = 0; h < headings_; ++h)
      if (cspace_->poseClass(x, y, h) != HeadingCSpace::Class::Blocked) return true;
    return false;
  }
  bool headingForward(const HeadingState& a) override {
    const bool ok = cspace_->moveFree(a.x, a.y, a.h);
    pollExact();
    return ok;
  }
  bool headingTurn(const HeadingState& a) override {
    const bool ok = cspace_->turnFree(a.x, a.y, a.h);
    pollExact();
    return ok;
  }
  bool headingTurnYaw(int x, int y, double from, double to) override {
    if (std::abs(angleDiff(to, from)) < 1e-12) return true;
    if (turnLayersFree(x, y, from, to)) return true;
    expensive();
    return motion(centre(x, y, from), centre(x, y, to));
  }

 private:
  /// The scene and world the configuration space is built on: the checker's own, or (margin)
  /// the footprint grown by the margin; a point robot becomes a 16-gon around a disc of it.
  void grow() {
    scene_ = fc_.scenePtr();
    world_ = fc_.worldPtr();
    if (!(margin_ > 0.0)) return;
    auto grown = std::make_shared<Scene>(fc_.scene());
    if (grown->robot.isPoint()) {
      std::vector<Eigen::Vector2d> disc;
      const double r = margin_ / std::cos(kPi / 16);  // the polygon contains the disc
      for (int i = 0; i < 16; ++i)
        disc.emplace_back(r * std::cos(2 * kPi * i / 16), r * std::sin(2 * kPi * i / 16));
      grown->robot.footprint = Polygon(std::move(disc));
    } else {
      grown->robot.footprint = grown->robot.footprint.buffered(margin_);
    }
    world_ = std::make_shared<const CollisionWorld>(*grown);
    scene_ = grown;
  }

  bool free(int x, int y) const {
    return cgrid_->cellClass(x, y) == ConfigurationGrid::CellClass::Free;
  }
  // The turn's arc lies in lattice turn sectors that the configuration space's layers prove free
  // (no exact check). SE2 interpolation turns the shorter way; a half turn is left to the exact
  // check.
  bool turnLayersFree(int x, int y, double from, double to) {
    const HeadingSet& hs = hsearch_->headings();
    const double delta = angleDiff(to, from);
    if (std::abs(delta) >= kPi - 1e-9) return false;
    int lo, hi;
    hs.bracket(from, lo, hi);
    if (delta > 0.0) {
      double covered = -std::abs(angleDiff(from, hs.yaw(lo)));
      for (int h = lo; covered < delta - 1e-12; h = hs.next(h)) {
        if (cspace_->turnClass(x, y, h) != HeadingCSpace::Class::Free) return false;
        covered += hs.turnAngle(h);
      }
    } else {
      double covered = -std::abs(angleDiff(hs.yaw(hi), from));
      for (int h = hi; covered < -delta - 1e-12;) {
        const int q = hs.prev(h);
        if (cspace_->turnClass(x, y, q) != HeadingCSpace::Class::Free) return false;
        covered += hs.turnAngle(q);
        h = q;
      }
    }
    return true;
  }

  // The arc from `from` to `to` (the shorter way, as SE2 interpolation) lies in 45 deg turn
  // sectors of the 8-direction configuration space that are free (exact verdicts, cached).
  bool sectorsFree(int x, int y, double from, double to) {
    const double delta = angleDiff(to, from);
    if (std::abs(delta) >= kPi - 1e-9) return false;  // direction ambiguous: the exact check
    const double step = kPi / 4.0;
    double lo = delta > 0.0 ? from : to;
    const double span = std::abs(delta);
    lo = std::fmod(lo, 2.0 * kPi);
    if (lo < 0.0) lo += 2.0 * kPi;
    int h = static_cast<int>(std::floor(lo / step)) & 7;
    // Sector h covers [h step, (h + 1) step]; walk CCW until the arc's end is covered.
    double covered = (std::floor(lo / step) + 1.0) * step - lo;
    for (;;) {
      const bool ok = cspace_->turnFree(x, y, h);
      pollExact();
      if (!ok) return false;
      if (covered >= span - 1e-12) return true;
      h = (h + 1) & 7;
      covered += step;
    }
  }
  // The distance field (shared with the clearance cost) is a sound lower bound only from the
  // configuration space's obstacle raster (ConfigurationGrid's bitmap holds Blocked cells only).
  bool distanceReady() {
    if (!cspace_ || !cspace_->built()) return false;
    return distanceField() != nullptr && !field_.empty();
  }

  std::uint64_t segmentsExact_ = 0, segmentsCertain_ = 0;
  const FootprintValidityChecker& fc_;
  double margin_;
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const CollisionWorld> world_;
  std::unique_ptr<HeadingCSpace> cspace_;
  std::unique_ptr<ConfigurationGrid> cgrid_;
  DistanceField field_;
  bool ready_ = false;
};

}  // namespace

std::unique_ptr<LatticeValidity> makeCSpaceLatticeValidity(const ob::SpaceInformationPtr& si,
                                                           const FootprintValidityChecker& fc,
                                                           const Lattice& lattice, bool se2,
                                                           int headings, double margin) {
  return std::make_unique<CSpaceLatticeValidity>(si, fc, lattice, se2, headings, margin);
}

}  // namespace wmrnav
