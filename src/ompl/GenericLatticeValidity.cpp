// LatticeValidity for any StateValidityChecker (LatticeValidity.h): si->isValid at lattice nodes
// (per cell and heading on SE2), si->checkMotion for every move and rotation, cached.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "wmrnav/ompl/LatticeValidity.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/planning/CellLatticeSearch.h"

namespace ob = ompl::base;

namespace wmrnav {
namespace {

/// Zero-initialised bytes allocated in 4 KiB chunks on first touch: the per-(cell, heading)
/// validity cache of a large map then costs memory only where the search goes, and a solve with
/// a short time limit does not start by clearing tens of megabytes.
class LazyBytes {
 public:
  void reset(std::size_t n) {
    chunks_.clear();
    chunks_.resize((n >> kBits) + 1);
    size_ = n;
  }
  // A lattice smaller than a chunk (a coarse level, a small space) gets a chunk of its size.
  std::size_t size() const { return size_; }
  std::uint8_t& operator[](std::size_t i) {
    auto& c = chunks_[i >> kBits];
    if (!c) c.reset(new std::uint8_t[std::min(std::size_t(1) << kBits, size_)]());
    return c[i & ((std::size_t(1) << kBits) - 1)];
  }

 private:
  static constexpr std::size_t kBits = 12;
  std::vector<std::unique_ptr<std::uint8_t[]>> chunks_;
  std::size_t size_ = 0;
};

// Validity cache bits per (cell, heading) of the heading lattice.
constexpr std::uint8_t kFwdKnown = 1, kFwdOk = 2, kRotKnown = 4, kRotOk = 8, kNodeKnown = 16,
                       kNodeOk = 32;

class GenericLatticeValidity final : public LatticeValidity {
 public:
  GenericLatticeValidity(const ob::SpaceInformationPtr& si, const Lattice& lattice, bool se2,
                         int headings)
      : LatticeValidity(si, lattice, se2, headings) {
    recordMotions_ = true;
    // One cache of 4 bytes per cell (node known / ok, move known / ok): one allocation per
    // chunk instead of four.
    cells_.reset(4 * lattice_.cellCount());
  }

  bool fast() const override { return false; }
  bool prepare(const std::function<bool()>&) override { return true; }

  // ---- cell lattice: per cell, bit d = heading d (SE2) or bit 0 (RealVector) ----
  bool cellUsable(int x, int y) override { return lattice_.inside(x, y); }
  std::vector<std::uint8_t> cellBitmap() override {
    return std::vector<std::uint8_t>(lattice_.cellCount(), 0);
  }
  bool cellMove(int x, int y, int d) override {
    const std::size_t i = lattice_.index(x, y);
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << d);
    if (cells_[4 * i + kMoveKnown] & bit) return (cells_[4 * i + kMoveOk] & bit) != 0;
    const int nx = x + griddir::kDx[d], ny = y + griddir::kDy[d];
    const std::size_t j = lattice_.index(nx, ny);
    const std::uint8_t nbit = static_cast<std::uint8_t>(se2_ ? (1u << d) : 1u);
    const double yaw = griddir::heading(d);
    bool ok;
    if (cells_[4 * j + kNodeKnownByte] & nbit) {
      ok = (cells_[4 * j + kNodeOkByte] & nbit) != 0;
    } else {
      expensive();
      poseToState(*si_->getStateSpace(), centre(nx, ny, yaw), st(0));
      ok = si_->isValid(st(0));
      cells_[4 * j + kNodeKnownByte] |= nbit;
      if (ok) cells_[4 * j + kNodeOkByte] |= nbit;
    }
    if (ok) {
      expensive();
      ok = motion(centre(x, y, yaw), centre(nx, ny, yaw), true);  // the target is valid
    }
    cells_[4 * i + kMoveKnown] |= bit;
    if (ok) cells_[4 * i + kMoveOk] |= bit;
    return ok;
  }
  bool cellTurn(int x, int y, int dirIn, int dirOut) override {
    if (!se2_ || dirIn == dirOut) return true;
    const std::uint64_t key = lattice_.index(x, y) * 64u + std::uint64_t(dirIn) * 8u + dirOut;
    auto it = rotCache_.find(key);
    if (it != rotCache_.end()) return it->second;
    expensive();
    const bool ok =
        motion(centre(x, y, griddir::heading(dirIn)), centre(x, y, griddir::heading(dirOut)));
    rotCache_.emplace(key, ok);
    return ok;
  }

  bool cellSegment(int x0, int y0, int x1, int y1) override {
    int steps = 0;
    const int d = latticeDirection(x1 - x0, y1 - y0, steps);
    if (d >= 0) {  // the chain of lattice moves (cached per move)
      for (int k = 0; k < steps; ++k)
        if (!cellMove(x0 + k * griddir::kDx[d], y0 + k * griddir::kDy[d], d)) return false;
      return true;
    }
    if (d < 0 && !steps && x0 == x1 && y0 == y1) return true;
    const std::uint64_t key = segmentKey(x0, y0, x1, y1);
    auto it = segments_.find(key);
    if (it != segments_.end()) return it->second;
    const double yaw = segmentYaw(x0, y0, x1, y1);
    expensive();
    poseToState(*si_->getStateSpace(), centre(x1, y1, yaw), st(0));
    bool ok = si_->isValid(st(0));
    if (ok) {
      expensive();
      ok = motion(centre(x0, y0, yaw), centre(x1, y1, yaw));
    }
    segments_.emplace(key, ok);
    return ok;
  }

  // ---- heading lattice ----
  bool headingCellUsable(int x, int y) override { return lattice_.inside(x, y); }
  bool headingForward(const HeadingState& a) override {
    const HeadingState b = hsearch_->apply(a, HeadingMove::Forward);
    if (!lattice_.inside(a.x, a.y) || !lattice_.inside(b.x, b.y)) return false;
    return cachedMotion(a, b, kFwdKnown, kFwdOk);
  }
  bool headingTurn(const HeadingState& a) override {
    return cachedMotion(a, HeadingState{a.x, a.y, hsearch_->headings().next(a.h)}, kRotKnown,
                        kRotOk);
  }

 private:
  Pose2 statePose(const HeadingState& s) const {
    return centre(s.x, s.y, hsearch_->headings().yaw(s.h));
  }
  std::uint8_t& hcache(const HeadingState& s) {
    if (hcache_.size() != hsearch_->stateCount()) hcache_.reset(hsearch_->stateCount());
    return hcache_[hsearch_->index(s)];
  }
  bool nodeValid(const HeadingState& s) {
    std::uint8_t& c = hcache(s);
    if (c & kNodeKnown) return (c & kNodeOk) != 0;
    expensive();
    poseToState(*si_->getStateSpace(), statePose(s), st(0));
    const bool ok = si_->isValid(st(0));
    c |= kNodeKnown | (ok ? kNodeOk : 0);
    return ok;
  }
  // The exact check of the motion a -> b, cached in a's bits (known, ok).
  bool cachedMotion(const HeadingState& a, const HeadingState& b, std::uint8_t known,
                    std::uint8_t okBit) {
    if (hcache(a) & known) return (hcache(a) & okBit) != 0;
    bool ok = nodeValid(a) && nodeValid(b);
    if (ok) {
      expensive();
      ok = motion(statePose(a), statePose(b), true);  // b is valid
    }
    hcache(a) |= known | (ok ? okBit : 0);
    return ok;
  }

  // Byte k of cell i at cells_[4 * i + k]: bit d (or bit 0) of direction d's node / move.
  static constexpr std::size_t kNodeKnownByte = 0, kNodeOkByte = 1, kMoveKnown = 2, kMoveOk = 3;
  LazyBytes cells_;
  std::unordered_map<std::uint64_t, bool> rotCache_;
  LazyBytes hcache_;
};

}  // namespace

std::unique_ptr<LatticeValidity> makeGenericLatticeValidity(const ob::SpaceInformationPtr& si,
                                                            const Lattice& lattice, bool se2,
                                                            int headings) {
  return std::make_unique<GenericLatticeValidity>(si, lattice, se2, headings);
}

}  // namespace wmrnav
