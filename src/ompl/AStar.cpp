#include "wmrnav/ompl/AStar.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <stdexcept>

#include "AStarImpl.h"
#include "wmrnav/ompl/AStarDefaults.h"
#include "wmrnav/ompl/DeclareParam.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"

namespace ob = ompl::base;

namespace wmrnav {
namespace {
// The search's bitmap. The generic checker (v == nullptr or not fast) knows no blocked cell in
// advance: its bitmap is all free whatever the query, so a search already sized for the lattice
// keeps it (nothing built, copied or allocated per solve; setup() sizes the coarsest level's).
constexpr std::size_t kSetupSizedCells = std::size_t(1) << 16;
void setSearchMap(CellLatticeSearch& search, const Lattice& lat, LatticeValidity* v) {
  if (v && v->fast()) {
    search.setMap(lat.width, lat.height, v->cellBitmap());
  } else if (search.width() != lat.width || search.height() != lat.height) {
    search.setMap(lat.width, lat.height, static_cast<const std::uint8_t*>(nullptr));
  }
}
}  // namespace

AStar::AStar(const ob::SpaceInformationPtr& si)
    : LatticePlanner(si, "wmrnav::AStar"), impl_(std::make_unique<Impl>()) {
  specs_.approximateSolutions = true;
  specs_.directed = true;
  declareMemberParam<double, &AStar::setResolution, &AStar::getResolution>(
      params_, this, "resolution", "0.:0.01:10.");
  declareMemberParam<int, &AStar::setConnectivity, &AStar::getConnectivity>(
      params_, this, "connectivity", "4:4:8");
  declareMemberParam<std::string, &AStar::setHeuristic, &AStar::getHeuristic>(params_, this,
                                                                              "heuristic");
  declareMemberParam<double, &AStar::setWeight, &AStar::getWeight>(params_, this, "weight",
                                                                   "1.:0.1:10.");
  declareMemberParam<unsigned long, &AStar::setMaxExpansions, &AStar::getMaxExpansions>(
      params_, this, "max_expansions");
  declareMemberParam<bool, &AStar::setApproximateSolutions, &AStar::getApproximateSolutions>(
      params_, this, "approximate_solutions", "0,1");
  declareMemberParam<std::string, &AStar::setLattice, &AStar::getLattice>(params_, this, "lattice");
  declareMemberParam<int, &AStar::setHeadings, &AStar::getHeadings>(params_, this, "headings",
                                                                    "0:8:32");
  declareMemberParam<bool, &AStar::setReverse, &AStar::getReverse>(params_, this, "reverse", "0,1");
  declareMemberParam<double, &AStar::setReverseCost, &AStar::getReverseCost>(
      params_, this, "reverse_cost", "1.:0.1:10.");
  declareMemberParam<double, &AStar::setTurnCost, &AStar::getTurnCost>(params_, this, "turn_cost",
                                                                       "0.:0.1:10.");
  declareMemberParam<double, &AStar::setMargin, &AStar::getMargin>(params_, this, "margin",
                                                                   "0.:0.05:1.");
  declareMemberParam<bool, &AStar::setAnyAngle, &AStar::getAnyAngle>(params_, this, "any_angle",
                                                                     "0,1");
  declareMemberParam<double, &AStar::setClearanceWeight, &AStar::getClearanceWeight>(
      params_, this, "clearance_weight", "0.:0.1:10.");
  declareMemberParam<double, &AStar::setClearanceDecay, &AStar::getClearanceDecay>(
      params_, this, "clearance_decay", "0.:1.:100.");
  declareMemberParam<double, &AStar::setClearanceRange, &AStar::getClearanceRange>(
      params_, this, "clearance_range", "0.:0.05:5.");
  declareMemberParam<std::string, &AStar::setClearanceFloor, &AStar::getClearanceFloor>(
      params_, this, "clearance_floor");
  declareMemberParam<bool, &AStar::setCostHeuristic, &AStar::getCostHeuristic>(
      params_, this, "cost_heuristic", "0,1");
  addPlannerProgressProperty("expansions INTEGER",
                             [this] { return std::to_string(expansions_.load()); });
  addPlannerProgressProperty("open list size INTEGER",
                             [this] { return std::to_string(openSize_.load()); });
}

AStar::~AStar() = default;

void AStar::setResolution(double r) {
  if (!(r >= 0.0) || !std::isfinite(r))
    throw std::invalid_argument("wmrnav::AStar: resolution must be >= 0 (0 = automatic)");
  resolution_ = r;
  setup_ = false;
}

double AStar::getResolution() const {
  return resolution_ > 0.0 ? resolution_ : (setup_ ? impl_->lattice.resolution : 0.0);
}

void AStar::setConnectivity(int c) {
  if (c != 4 && c != 8) throw std::invalid_argument("wmrnav::AStar: connectivity must be 4 or 8");
  connectivity_ = c;
  if (!setupNote_.empty()) {
    autoNote_ = setupNote_ + anyAngleNote();
    autoNoteExtended_ = false;
  }
}

void AStar::setAnyAngle(bool b) {
  anyAngle_ = b;
  if (!setupNote_.empty()) {
    autoNote_ = setupNote_ + anyAngleNote();
    autoNoteExtended_ = false;
  }
}

std::string AStar::anyAngleNote() const {
  if (headingLattice_) return anyAngle_ ? "; any_angle ignored (heading lattice)" : "";
  if (anyAngle_ && connectivity_ != 8) return "; any_angle off (connectivity 4)";
  if (anyAngle_ && impl_ && !impl_->fast)
    return "; any_angle off (plain validity checker: a line of sight would be one "
           "si->checkMotion per expansion)";
  return anyAngle_ ? "; any_angle on" : "; any_angle off";
}

void AStar::setHeuristic(const std::string& h) {
  try {
    heuristic_ = static_cast<int>(parseGridHeuristic(h));
  } catch (const std::exception& e) {
    // std::invalid_argument: OMPL's ParamSet turns it into setParam() == false.
    throw std::invalid_argument(std::string("wmrnav::AStar: ") + e.what());
  }
}

std::string AStar::getHeuristic() const { return toString(static_cast<GridHeuristic>(heuristic_)); }

void AStar::setWeight(double w) {
  if (!(w >= 1.0) || !std::isfinite(w))
    throw std::invalid_argument("wmrnav::AStar: weight must be finite and >= 1");
  weight_ = w;
}

void AStar::setLattice(const std::string& l) {
  if (l != "auto" && l != "cell" && l != "heading")
    throw std::invalid_argument(
        "wmrnav::AStar: lattice must be 'auto', 'cell' or 'heading', got '" + l + "'");
  latticeSetting_ = l;
  headingLattice_ = l == "heading";
  setup_ = false;
}

void AStar::setHeadings(int n) {
  if (n != 0 && n != 8 && n != 16 && n != 32)
    throw std::invalid_argument("wmrnav::AStar: headings must be 0 (automatic), 8, 16 or 32");
  headingsSetting_ = n;
  if (n != 0) headings_ = n;
  setup_ = false;
}

void AStar::setReverseCost(double c) {
  if (!(c >= 1.0) || !std::isfinite(c))
    throw std::invalid_argument("wmrnav::AStar: reverse_cost must be finite and >= 1");
  reverseCost_ = c;
}

void AStar::setTurnCost(double c) {
  if (!(c >= 0.0) || !std::isfinite(c))
    throw std::invalid_argument("wmrnav::AStar: turn_cost must be finite and >= 0");
  turnCost_ = c;
}

void AStar::setMargin(double m) {
  if (!(m >= 0.0 && m <= 1000.0))
    throw std::invalid_argument("wmrnav::AStar: margin must be in [0, 1000] m");
  if (m != margin_) resetCaches();  // the configuration space is built for the grown footprint
  margin_ = m;
}

bool AStar::usesFastPath() const { return impl_->fast; }
const Lattice& AStar::lattice() const { return impl_->lattice; }

void AStar::setup() {
  ob::Planner::setup();
  Impl& m = *impl_;
  const auto& space = si_->getStateSpace();
  ob::RealVectorBounds rb(2);
  if (space->getType() == ob::STATE_SPACE_SE2) {
    m.se2 = true;
    rb = space->as<ob::SE2StateSpace>()->getBounds();
  } else if (space->getType() == ob::STATE_SPACE_REAL_VECTOR && space->getDimension() == 2) {
    m.se2 = false;
    rb = space->as<ob::RealVectorStateSpace>()->getBounds();
  } else {
    setup_ = false;
    throw ompl::Exception("wmrnav::AStar: state space '" + space->getName() +
                          "' is neither SE2 nor 2-D RealVector");
  }
  const Bounds bounds(rb.low[0], rb.low[1], rb.high[0], rb.high[1]);
  const FootprintValidityChecker* fc = footprintChecker(*si_);
  m.fast = fc != nullptr && (m.se2 || fc->scene().robot.isPoint());
  // Automatic choices (AStarDefaults.h, docs/plugins.md "Automatic choices").
  AStarProblemTraits traits;
  traits.se2 = m.se2;
  traits.footprintChecker = fc != nullptr;
  traits.fastPath = m.fast;
  traits.pointRobot = !fc || fc->scene().robot.isPoint();
  traits.inscribedRadius = fc && !traits.pointRobot ? fc->world().inscribedRadius() : 0.0;
  traits.circumscribedRadius = fc && !traits.pointRobot ? fc->world().circumscribedRadius() : 0.0;
  traits.width = bounds.width();
  traits.height = bounds.height();
  traits.mapCell = fc && fc->scene().grid ? fc->scene().grid->resolution() : 0.0;
  traits.validityResolution = si_->getStateValidityCheckingResolution() * space->getMaximumExtent();
  AStarSettings settings;
  settings.lattice = latticeSetting_;
  settings.headings = headingsSetting_;
  settings.resolution = resolution_;
  const AStarChoices choice = astar_defaults::choose(traits, settings);
  headingLattice_ = choice.headingLattice;
  headings_ = choice.headings;
  const double res = choice.resolution;
  setupNote_ = choice.note;
  const bool clearanceWanted = clearanceWeight_ > 0.0 || clearanceFloor_ != 0.0;
  if (clearanceWanted && !m.fast) {
    // Never silent: the generic path has no map to build a distance field from.
    setupNote_ +=
        ", clearance cost off (generic validity path: needs wmrnav::FootprintValidityChecker)";
    OMPL_WARN(
        "%s: clearance_weight / clearance_floor ignored: the validity checker is not a "
        "wmrnav::FootprintValidityChecker (no distance field)",
        getName().c_str());
  }
  autoNote_ = setupNote_ + anyAngleNote();
  autoNoteExtended_ = false;
  clearanceNote_.clear();
  OMPL_INFORM("%s: %s", getName().c_str(), autoNote_.c_str());
  try {
    m.lattice = Lattice::over(bounds, res);
  } catch (const std::exception& e) {
    setup_ = false;
    throw ompl::Exception(std::string("wmrnav::AStar: ") + e.what());
  }
  // Coarse-to-fine levels (AStarDefaults.h); each keeps its search workspace across queries.
  // A generic fine search keeps its (all-free) map only while the path stays generic.
  if (!m.fast) m.search = CellLatticeSearch{};
  m.coarse.clear();
  m.coarse.reserve(choice.coarseFactors.size());
  for (int k : choice.coarseFactors) {
    m.coarse.emplace_back();
    m.coarse.back().lattice = Lattice::over(bounds, res * k);
    // Levels exist only on the generic path, whose search map is all free (no map-derived
    // data): the coarsest, which every solve searches first, is sized once here when small
    // (microseconds; the workspace is kept across queries); the others, and a large one, by
    // the first solve that needs them, under its termination condition.
    if (m.coarse.size() == 1 && m.coarse.back().lattice.cellCount() <= kSetupSizedCells)
      setSearchMap(m.coarse.back().search, m.coarse.back().lattice, nullptr);
  }
  // Map-derived data (configuration space / grid, search map) is built by solve() under its
  // termination condition and dropped by clear(): every solve after clear() starts cold.
  OMPL_DEBUG("%s: %s path, lattice %d x %d at %g m", getName().c_str(), m.fast ? "fast" : "generic",
             m.lattice.width, m.lattice.height, res);
  resetCaches();
}

double AStar::lastMapBuildSeconds() const { return impl_->buildSeconds; }

std::uint64_t AStar::exactChecks() const {
  return impl_->validity ? impl_->validity->exactChecks() : 0;
}

void AStar::resetCaches() {
  Impl& m = *impl_;
  m.validity.reset();
  m.mapReady = false;
  for (Impl::CellLevel& l : m.coarse) {
    l.validity.reset();
    l.ready = false;
  }
}

double AStar::lastResolution() const { return impl_->solvedResolution; }

double AStar::lastSearchCost() const { return impl_->searchCost; }

bool AStar::prepareMap(const ob::PlannerTerminationCondition& ptc) {
  Impl& m = *impl_;
  if (!m.mapReady) {
    const bool heading = m.se2 && headingLattice_;
    if (!m.validity)
      m.validity = LatticeValidity::make(si_, m.lattice, m.se2, heading ? headings_ : 0, margin_);
    const bool built = m.validity->prepare([&ptc] { return ptc(); });
    m.buildSeconds = m.validity->buildSeconds();
    if (!built) return false;
    if (!heading) setSearchMap(m.search, m.lattice, m.validity.get());
    m.mapReady = true;
  }
  m.validity->begin(ptc);  // this query's ptc for the expensive checks
  return true;
}

ob::PlannerStatus AStar::mapTimeout() {
  return fail(ob::PlannerStatus::TIMEOUT,
              "time limit reached while building the configuration space (" +
                  std::to_string(impl_->buildSeconds) + " s)");
}

void AStar::clear() {
  LatticePlanner::clear();
  impl_->clearQuery();
  expansions_ = 0;
  maxOpen_ = 0;
  openSize_ = 0;
  // As OMPL's planners: nothing of a previous query survives, validity caches and the
  // map-derived configuration space included (built again, under the ptc, by the next solve).
  resetCaches();
}

ob::PlannerStatus AStar::solve(const ob::PlannerTerminationCondition& ptc) {
  try {
    checkValidity();
  } catch (const std::exception& e) {
    return fail(ob::PlannerStatus::ABORT, e.what());
  }
  lastFailure_.clear();
  Impl& m = *impl_;
  try {
    const ob::GoalRegion* region = nullptr;
    ob::PlannerStatus status;
    m.links.clear();
    m.reachedLink.reset();
    if (!readQuery(m.starts, m.goals, region, status)) return status;
    if (margin_ > 0.0 && !m.fast)
      return fail(ob::PlannerStatus::ABORT,
                  "margin > 0 needs wmrnav's footprint checker (the configuration-space path); "
                  "this space's checker cannot grow the footprint");
    // With coarse-to-fine levels (generic checker) the fine lattice's map is prepared only when
    // its search runs (solveLattices): most queries end on a coarse level, and preparing the fine
    // one first (its bitmap, search map and caches after every clear()) cost as much as the search.
    if (m.coarse.empty() && !prepareMap(ptc)) return mapTimeout();
    if (!prepareClearance(ptc, true))
      return fail(ob::PlannerStatus::TIMEOUT,
                  "time limit reached while building the clearance cost");
    const bool floored = m.clearance.params().floor > 0.0;
    ob::PlannerStatus st = solveLattices(ptc, region);
    if (floored && m.exhausted && !ptc()) {
      // The floor is a clearance estimate, the lattice's moves are exact: when it left no path,
      // search again without it (never makes a solvable query unsolvable), and say so.
      const std::string note = clearanceNote_;
      if (!prepareClearance(ptc, false))
        return fail(ob::PlannerStatus::TIMEOUT,
                    "time limit reached while building the clearance cost");
      clearanceNote_ = note + "; no path above the floor: searched again without it";
      autoNote_ = setupNote_ + ", " + clearanceNote_ + anyAngleNote();
      autoNoteExtended_ = true;
      OMPL_INFORM("%s: %s", getName().c_str(), clearanceNote_.c_str());
      m.links.clear();
      m.reachedLink.reset();
      lastFailure_.clear();
      st = solveLattices(ptc, region);
    }
    return st;
  } catch (const std::exception& e) {
    return fail(ob::PlannerStatus::CRASH, std::string("internal error: ") + e.what());
  }
}

ob::PlannerStatus AStar::solveLattices(const ob::PlannerTerminationCondition& ptc,
                                       const ob::GoalRegion* region) {
  Impl& m = *impl_;
  m.exhausted = false;
  if (m.se2 && headingLattice_) return solveHeading(ptc, region);
  bool finer = false;
  for (Impl::CellLevel& l : m.coarse) {
    if (!l.validity) l.validity = LatticeValidity::make(si_, l.lattice, m.se2, 0);
    if (!l.ready) {
      l.validity->prepare([&ptc] { return ptc(); });  // generic: nothing to build
      setSearchMap(l.search, l.lattice, l.validity.get());
      l.ready = true;
    }
    l.validity->begin(ptc);
    const ob::PlannerStatus st =
        solveCell(ptc, region, l.lattice, *l.validity, l.search, false, finer);
    if (!finer) return st;
    m.links.clear();
    m.reachedLink.reset();
  }
  if (!prepareMap(ptc)) return mapTimeout();
  return solveCell(ptc, region, m.lattice, *m.validity, m.search, true, finer);
}

void AStar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  const Impl& m = *impl_;
  if (!m.hadSearch) return;
  if (m.lastHeading)
    headingPlannerData(data);
  else
    cellPlannerData(data);
  data.properties["expansions INTEGER"] = std::to_string(expansions_.load());
}

}  // namespace wmrnav
