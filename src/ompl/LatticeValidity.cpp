#include "wmrnav/ompl/LatticeValidity.h"

#include <ompl/base/DiscreteMotionValidator.h>

#include <algorithm>
#include <cmath>
#include <typeinfo>

#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/planning/CellLatticeSearch.h"

namespace ob = ompl::base;

namespace wmrnav {
namespace {
// Up to this many recorded motions accepted() scans instead of sorting.
constexpr std::size_t kScanAccepted = 64;
}  // namespace

// The two implementations (CSpaceLatticeValidity.cpp, GenericLatticeValidity.cpp).
std::unique_ptr<LatticeValidity> makeCSpaceLatticeValidity(const ob::SpaceInformationPtr& si,
                                                           const FootprintValidityChecker& fc,
                                                           const Lattice& lattice, bool se2,
                                                           int headings, double margin);
std::unique_ptr<LatticeValidity> makeGenericLatticeValidity(const ob::SpaceInformationPtr& si,
                                                            const Lattice& lattice, bool se2,
                                                            int headings);

LatticeValidity::LatticeValidity(ob::SpaceInformationPtr si, const Lattice& lattice, bool se2,
                                 int headings)
    : si_(std::move(si)), lattice_(lattice), se2_(se2), headings_(headings) {
  scratch_.reserve(4);
  for (int i = 0; i < 4; ++i) scratch_.push_back(si_->allocState());
  // Only OMPL's own validator exactly: a user's motion validator is always asked itself.
  const ob::MotionValidatorPtr& mv = si_->getMotionValidator();
  discrete_ = mv && typeid(*mv) == typeid(ob::DiscreteMotionValidator);
}

LatticeValidity::~LatticeValidity() {
  for (ob::State* s : scratch_) si_->freeState(s);
}

std::unique_ptr<LatticeValidity> LatticeValidity::make(const ob::SpaceInformationPtr& si,
                                                       const Lattice& lattice, bool se2,
                                                       int headings, double margin) {
  const FootprintValidityChecker* fc = footprintChecker(*si);
  if (fc && (se2 || fc->scene().robot.isPoint()))
    return makeCSpaceLatticeValidity(si, *fc, lattice, se2, headings, margin);
  return makeGenericLatticeValidity(si, lattice, se2, headings);
}

void LatticeValidity::begin(const ob::PlannerTerminationCondition& ptc) {
  ptc_ = &ptc;
  timedOut_ = false;
  expensive_ = 0;
  polledAt_ = exactChecks();
}

void LatticeValidity::expensive() {
  // Poll the ptc every 16 exact checks: these can cost tens of microseconds each.
  if ((++expensive_ & 15u) == 0 && ptc_ && (*ptc_)()) timedOut_ = true;
}

void LatticeValidity::pollExact() {
  // The configuration space runs exact checks inside: poll the ptc every 16 of them.
  const std::uint64_t n = exactChecks();
  if (n >= polledAt_ + 16) {
    polledAt_ = n;
    if (ptc_ && (*ptc_)()) timedOut_ = true;
  }
}

Pose2 LatticeValidity::centre(int x, int y, double yaw) const {
  const Eigen::Vector2d c = lattice_.centre(x, y);
  return Pose2(c.x(), c.y(), se2_ ? yaw : 0.0);
}

bool LatticeValidity::discreteMotion(const ob::State* s1, const ob::State* s2, bool endValid) {
  // As ompl::base::DiscreteMotionValidator::checkMotion (OMPL 1.5.2): s1 is assumed valid, s2
  // is checked first, then the interior states mid = (first + last) / 2 of [1, nd - 1] in
  // breadth-first bisection order; the first invalid state ends the check. Saves the validator's
  // per-call state allocation and std::queue (a tenth of a lattice solve with a cheap checker).
  if (!endValid && !si_->isValid(s2)) return false;
  const ob::StateSpace& space = *si_->getStateSpace();
  const int nd = static_cast<int>(space.validSegmentCount(s1, s2));
  if (nd < 2) return true;
  queue_.clear();
  queue_.reserve(static_cast<std::size_t>(nd));  // every interior state is queued at most once
  queue_.emplace_back(1, nd - 1);
  ob::State* test = st(3);
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const std::pair<int, int> x = queue_[head];
    const int mid = (x.first + x.second) / 2;
    space.interpolate(s1, s2, static_cast<double>(mid) / static_cast<double>(nd), test);
    if (!si_->isValid(test)) return false;
    if (x.first < mid) queue_.emplace_back(x.first, mid - 1);
    if (x.second > mid) queue_.emplace_back(mid + 1, x.second);
  }
  return true;
}

bool LatticeValidity::motion(const Pose2& a, const Pose2& b, bool endValid) {
  const ob::StateSpace& space = *si_->getStateSpace();
  poseToState(space, a, st(1));
  poseToState(space, b, st(2));
  const bool ok =
      discrete_ ? discreteMotion(st(1), st(2), endValid) : si_->checkMotion(st(1), st(2));
  if (ok && recordMotions_) {
    if (accepted_.empty()) accepted_.reserve(32);  // no chain of reallocations for a small solve
    accepted_.push_back({a.x, a.y, a.yaw, b.x, b.y, b.yaw});
  }
  return ok;
}

bool LatticeValidity::accepted(const Pose2& a, const Pose2& b) const {
  if (!recordMotions_) return false;
  const std::array<double, 6> key{a.x, a.y, a.yaw, b.x, b.y, b.yaw};
  // A small solve's few dozen motions: a scan (no sort, a fraction of the code).
  if (accepted_.size() <= kScanAccepted) {
    for (const std::array<double, 6>& m : accepted_)  // a plain loop: a few bytes of code
      if (m == key) return true;
    return false;
  }
  if (acceptedSorted_ != accepted_.size()) {  // motions recorded since the last query
    std::sort(accepted_.begin(), accepted_.end());
    acceptedSorted_ = accepted_.size();
  }
  return std::binary_search(accepted_.begin(), accepted_.end(), key);
}

bool LatticeValidity::cellTurnYaw(int x, int y, double from, double to) {
  if (!se2_ || std::abs(angleDiff(to, from)) < 1e-12) return true;
  expensive();
  return motion(centre(x, y, from), centre(x, y, to));
}

bool LatticeValidity::headingTurnYaw(int x, int y, double from, double to) {
  if (std::abs(angleDiff(to, from)) < 1e-12) return true;
  expensive();
  return motion(centre(x, y, from), centre(x, y, to));
}

int LatticeValidity::latticeDirection(int dx, int dy, int& steps) {
  if (!dx && !dy) return -1;
  const int ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy;
  if (ax && ay && ax != ay) return -1;
  steps = ax > ay ? ax : ay;
  const int ux = dx / steps, uy = dy / steps;
  for (int d = 0; d < 8; ++d)
    if (griddir::kDx[d] == ux && griddir::kDy[d] == uy) return d;
  return -1;
}

double LatticeValidity::segmentYaw(int x0, int y0, int x1, int y1) {
  int steps = 0;
  const int d = latticeDirection(x1 - x0, y1 - y0, steps);
  if (d >= 0) return griddir::heading(d);
  return std::atan2(double(y1 - y0), double(x1 - x0));
}

}  // namespace wmrnav
