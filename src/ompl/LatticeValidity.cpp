#include "wmrnav/ompl/LatticeValidity.h"

#include <cmath>

#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/planning/CellLatticeSearch.h"

namespace ob = ompl::base;

namespace wmrnav {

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
  for (int i = 0; i < 3; ++i) scratch_.push_back(si_->allocState());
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

bool LatticeValidity::motion(const Pose2& a, const Pose2& b) {
  const ob::StateSpace& space = *si_->getStateSpace();
  poseToState(space, a, st(1));
  poseToState(space, b, st(2));
  const bool ok = si_->checkMotion(st(1), st(2));
  if (ok && recordMotions_) accepted_.insert({a.x, a.y, a.yaw, b.x, b.y, b.yaw});
  return ok;
}

bool LatticeValidity::accepted(const Pose2& a, const Pose2& b) const {
  return recordMotions_ && accepted_.count({a.x, a.y, a.yaw, b.x, b.y, b.yaw}) > 0;
}

std::size_t LatticeValidity::MotionHash::operator()(const std::array<double, 6>& k) const {
  std::size_t h = 1469598103934665603ull;
  for (double d : k) h = (h ^ std::hash<double>()(d)) * 1099511628211ull;
  return h;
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
