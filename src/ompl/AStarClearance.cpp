// wmrnav::AStar's clearance-aware cost (AStar.h, docs/clearance.md): parameters, the per-query
// cost layer (distance field -> bottleneck floor -> ClearanceCost) and the search options both
// lattices share.
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <string>

#include "AStarImpl.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"

namespace ob = ompl::base;

namespace wmrnav {
namespace {
void checkNonNegative(double v, const char* name) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("wmrnav::AStar: ") + name + " must be finite and >= 0");
}
std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}
}  // namespace

void AStar::setClearanceWeight(double w) {
  checkNonNegative(w, "clearance_weight");
  clearanceWeight_ = w;
  setup_ = false;  // the setup note says whether the cost is on
}

void AStar::setClearanceDecay(double k) {
  checkNonNegative(k, "clearance_decay");
  clearanceDecay_ = k;
}

void AStar::setClearanceRange(double r) {
  checkNonNegative(r, "clearance_range");
  clearanceRange_ = r;
}

void AStar::setClearanceFloor(const std::string& f) {
  if (f == "auto") {
    clearanceFloor_ = -1.0;
  } else {
    std::size_t used = 0;
    double v = -1.0;
    try {
      v = std::stod(f, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != f.size() || !(v >= 0.0 && v <= 1.0))
      throw std::invalid_argument(
          "wmrnav::AStar: clearance_floor must be 'auto' or a fraction in [0, 1], got '" + f + "'");
    clearanceFloor_ = v;
  }
  setup_ = false;
}

std::string AStar::getClearanceFloor() const {
  return clearanceFloor_ < 0.0 ? "auto" : fmt(clearanceFloor_);
}

bool AStar::prepareClearance(const ob::PlannerTerminationCondition& ptc, bool withFloor) {
  Impl& m = *impl_;
  m.clearance = ClearanceCost{};
  const double fraction =
      clearanceFloor_ < 0.0 ? astar_defaults::kClearanceFloorFraction : clearanceFloor_;
  if (!(clearanceWeight_ > 0.0) && !(fraction > 0.0)) {
    clearanceNote_ = "clearance cost off (clearance_weight 0, clearance_floor 0)";
    autoNote_ = setupNote_ + ", " + clearanceNote_ + anyAngleNote();
    autoNoteExtended_ = true;
    return true;
  }
  if (!m.fast) {
    static const char kGeneric[] = "clearance cost off (generic validity path)";
    if (clearanceNote_ != kGeneric) clearanceNote_ = kGeneric;
    if (autoNoteExtended_) {  // the setup note already says why the cost is off
      autoNote_ = setupNote_ + anyAngleNote();
      autoNoteExtended_ = false;
    }
    return true;
  }
  const std::clock_t t0 = std::clock();
  const DistanceField* field = m.validity->distanceField();
  const std::clock_t t1 = std::clock();
  if (ptc() || !field) return false;
  const FootprintValidityChecker* fc = footprintChecker(*si_);
  const bool point = !fc || fc->scene().robot.isPoint();
  const double inscribed = point ? 0.0 : fc->world().inscribedRadius();
  const Lattice& lat = m.lattice;
  const double res = lat.resolution;
  ClearanceCost::Params cp;
  cp.weight = clearanceWeight_;
  cp.decay = clearanceDecay_;
  cp.range = clearanceRange_;
  cp.inscribed = inscribed;
  // Around start and goal the floor is lifted on the connections' 3 x 3 cells only: the
  // bottleneck includes the start and goal cells themselves, so a tight start lowers the floor
  // (floor <= fraction x its clearance) instead of hiding a graze near it.
  const double exempt = 1.5;
  std::string floorNote = "no floor";
  if (withFloor && fraction > 0.0 && !m.starts.empty() && !m.goals.empty()) {
    int sx, sy, gx, gy;
    lat.cellOf(m.starts.front().x, m.starts.front().y, sx, sy);
    lat.cellOf(m.goals.front().x, m.goals.front().y, gx, gy);
    const double b = ClearanceCost::bottleneck(*field, inscribed, astar_defaults::kClearanceCap, sx,
                                               sy, gx, gy, exempt);
    cp.floor = fraction * b;
    floorNote = "floor " + fmt(cp.floor) + " m (" + fmt(fraction) + " x bottleneck " + fmt(b) +
                " m, cap " + fmt(astar_defaults::kClearanceCap) + " m)";
    if (!(cp.floor > 0.0)) floorNote = "no floor (bottleneck 0)";
  } else if (!withFloor) {
    floorNote = "floor off";
  }
  if (ptc()) return false;
  m.clearance.build(*field, cp);
  if (cp.floor > 0.0) {
    int x, y;
    for (const Pose2& s : m.starts) {
      lat.cellOf(s.x, s.y, x, y);
      m.clearance.exempt(x, y, exempt);
    }
    for (const Pose2& g : m.goals) {
      lat.cellOf(g.x, g.y, x, y);
      m.clearance.exempt(x, y, exempt);
    }
  }
  const double ms = 1e3 * double(std::clock() - t0) / CLOCKS_PER_SEC;
  const double fieldMs = 1e3 * double(t1 - t0) / CLOCKS_PER_SEC;
  clearanceNote_ = "clearance weight " + fmt(cp.weight) + ", decay " + fmt(cp.decay) +
                   " /m, range " + fmt(cp.range) + " m, " + floorNote + "; layer " + fmt(ms) +
                   " ms CPU (distance field " + fmt(fieldMs) + " ms)";
  autoNote_ = setupNote_ + ", " + clearanceNote_ + anyAngleNote();
  autoNoteExtended_ = true;
  OMPL_DEBUG("%s: %s", getName().c_str(), clearanceNote_.c_str());
  return true;
}

SearchParams AStar::searchParams(LatticeValidity& v, const ob::PlannerTerminationCondition& ptc) {
  SearchParams p;
  p.heuristic = static_cast<GridHeuristic>(heuristic_);
  p.weight = weight_;
  p.maxExpansions = maxExpansions_;
  p.costHeuristic = costHeuristic_;
  p.checkInterval = 128;
  p.terminate = [&v, &ptc] { return v.timedOut() || ptc(); };
  p.progress = [this](std::uint64_t e, std::size_t open) {
    expansions_ = e;
    openSize_ = open;
  };
  return p;
}

}  // namespace wmrnav
