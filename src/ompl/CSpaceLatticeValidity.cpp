// LatticeValidity on wmrnav's footprint checker (LatticeValidity.h): the per-heading
// configuration space (footprint robot) or the ConfigurationGrid (point robot).
#include <ctime>

#include "wmrnav/core/Angle.h"
#include "wmrnav/grid/ConfigurationGrid.h"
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
                        const Lattice& lattice, bool se2, int headings)
      : LatticeValidity(si, lattice, se2, headings), fc_(fc) {}

  bool fast() const override { return true; }

  bool prepare(const std::function<bool()>& stop) override {
    if (ready_) return true;
    const bool footprint = se2_ && !fc_.scene().robot.isPoint();
    if (headings_ > 0 || footprint) {
      // The per-heading configuration space, built (resumably) under `stop`: the lattice headings
      // on the heading lattice; the 8 directions on the cell lattice (a cell move heads along
      // its direction; rotations are 45 deg sectors).
      if (!cspace_)
        cspace_ = std::make_unique<HeadingCSpace>(fc_.scene(), fc_.worldPtr(), lattice_,
                                                  headings_ > 0 ? headings_ : 8);
      const bool built = cspace_->build(stop);
      buildSeconds_ = cspace_->buildSeconds();
      ready_ = built;
      return built;
    }
    const auto t0 = std::clock();
    try {
      cgrid_ = std::make_unique<ConfigurationGrid>(fc_.scene(), fc_.worldPtr(), lattice_, stop);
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
    if (cspace_) return cspace_->exactChecks();
    if (cgrid_) return cgrid_->collisionChecks();
    return 0;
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
    expensive();
    return motion(centre(x, y, from), centre(x, y, to));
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

  const FootprintValidityChecker& fc_;
  std::unique_ptr<HeadingCSpace> cspace_;
  std::unique_ptr<ConfigurationGrid> cgrid_;
  DistanceField field_;
  bool ready_ = false;
};

}  // namespace

std::unique_ptr<LatticeValidity> makeCSpaceLatticeValidity(const ob::SpaceInformationPtr& si,
                                                           const FootprintValidityChecker& fc,
                                                           const Lattice& lattice, bool se2,
                                                           int headings) {
  return std::make_unique<CSpaceLatticeValidity>(si, fc, lattice, se2, headings);
}

}  // namespace wmrnav
