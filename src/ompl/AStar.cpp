#include "wmrnav/planning/AStar.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "wmrnav/core/Angle.h"
#include "wmrnav/grid/ConfigurationGrid.h"
#include "wmrnav/grid/HeadingCSpace.h"
#include "wmrnav/ompl/AStarDefaults.h"
#include "wmrnav/ompl/FootprintValidityChecker.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/planning/CellLatticeSearch.h"
#include "wmrnav/planning/HeadingLatticeSearch.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace wmrnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Direction of the step from a to b (neighbours), or -1.
int stepDir(const GridCell& a, const GridCell& b) {
  for (int d = 0; d < 8; ++d)
    if (b.x - a.x == griddir::kDx[d] && b.y - a.y == griddir::kDy[d]) return d;
  return -1;
}

/// Appends q unless it repeats the last pose; splits half turns in place so every
/// interpolation agrees on the turning direction (CCW).
void appendPose(std::vector<Pose2>& poses, const Pose2& q, bool se2) {
  if (!poses.empty()) {
    const Pose2& b = poses.back();
    if (std::abs(b.x - q.x) < 1e-12 && std::abs(b.y - q.y) < 1e-12 &&
        (!se2 || std::abs(angleDiff(q.yaw, b.yaw)) < 1e-12))
      return;
    if (se2 && std::abs(angleDiff(q.yaw, b.yaw)) > 0.75 * kPi + 1e-9 &&
        std::abs(b.x - q.x) < 1e-12 && std::abs(b.y - q.y) < 1e-12) {
      const double half = 0.5 * angleDiff(q.yaw, b.yaw);
      poses.push_back(Pose2(b.x, b.y, wrapAngle(b.yaw + half)));
    }
  }
  poses.push_back(q);
}

/// Merges straight runs (same yaw, collinear, same direction of travel) into one segment.
std::vector<Pose2> mergeStraightRuns(const std::vector<Pose2>& poses, bool se2, double res) {
  std::vector<Pose2> merged;
  for (const Pose2& q : poses) {
    if (merged.size() >= 2) {
      const Pose2& a = merged[merged.size() - 2];
      const Pose2& b = merged.back();
      const double ux = b.x - a.x, uy = b.y - a.y, vx = q.x - b.x, vy = q.y - b.y;
      const bool translating = std::hypot(ux, uy) > 1e-12 && std::hypot(vx, vy) > 1e-12;
      const bool sameYaw = !se2 || (std::abs(angleDiff(a.yaw, b.yaw)) < 1e-12 &&
                                    std::abs(angleDiff(b.yaw, q.yaw)) < 1e-12);
      if (translating && sameYaw && std::abs(ux * vy - uy * vx) < 1e-12 * res * res &&
          ux * vx + uy * vy > 0.0) {
        merged.back() = q;
        continue;
      }
    }
    merged.push_back(q);
  }
  return merged;
}

// Validity cache bits per (cell, heading) of the "heading" lattice.
constexpr std::uint8_t kFwdKnown = 1, kFwdOk = 2, kRotKnown = 4, kRotOk = 8, kNodeKnown = 16,
                       kNodeOk = 32;
// How far along the start's / goal's heading line connections reach [m].
constexpr double kLineReach = 3.0;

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
  std::size_t size() const { return size_; }
  std::uint8_t& operator[](std::size_t i) {
    auto& c = chunks_[i >> kBits];
    if (!c) c.reset(new std::uint8_t[std::size_t(1) << kBits]());
    return c[i & ((std::size_t(1) << kBits) - 1)];
  }

 private:
  static constexpr std::size_t kBits = 12;
  std::vector<std::unique_ptr<std::uint8_t[]>> chunks_;
  std::size_t size_ = 0;
};

}  // namespace

struct AStar::Impl {
  bool se2 = false;
  bool fast = false;
  Lattice lattice;
  CellLatticeSearch search;
  std::unique_ptr<ConfigurationGrid> cgrid;  // fast path, cell lattice
  std::unique_ptr<HeadingCSpace> cspace;     // fast path, heading lattice
  // Generic path caches: per cell, bit d = heading d (SE2) or bit 0 (RealVector).
  LazyBytes nodeKnown, nodeOk, moveKnown, moveOk;
  bool mapReady = false;      // cgrid (fast path) and search map built for this setup
  double buildSeconds = 0.0;  // CPU time of the last map build (inside solve)
  std::unordered_map<std::uint64_t, bool> rotCache;

  // Per-query data.
  struct Source {
    GridCell cell;
    double entryYaw = 0.0;
    std::uint8_t rotKnown = 0, rotOk = 0;
  };
  struct GoalLink {
    GridCell cell;
    int goal = 0;      // index into goals
    double yaw = 0.0;  // heading of the connecting move (or the goal's yaw if zero-length)
  };
  std::vector<Source> sources;
  std::vector<Pose2> starts;  // start poses (index = sources' start)
  std::vector<Pose2> goals;
  std::vector<GoalLink> links;
  std::optional<GoalLink> reachedLink;  // set by the goal test
  bool hadSearch = false;
  std::vector<ob::State*> scratch;  // temporary states for checks

  // "heading" lattice.
  HeadingLatticeSearch hsearch;
  LazyBytes hcache;          // per (cell, heading): k* bits above; survives clear()
  bool lastHeading = false;  // the last search was on the heading lattice
  // A connection's fixed part, checked once: a -> b -> c. Start: the start, turned to the drive
  // yaw, at the cell centre. Goal: the cell centre at the drive yaw, the goal position, the goal.
  struct Drive {
    Pose2 a, b, c;
    int known = 0;  // 0 unknown, 1 free, -1 collides
  };
  struct HSource {
    int start = 0;
    int drive = 0;
    HeadingState state;  // after the last turn, from the drive yaw to a lattice heading
  };
  struct HLink {
    int goal = 0;
    int drive = 0;
  };
  std::vector<Drive> drives;
  std::vector<HSource> hsources;
  std::vector<HLink> hlinks;
  std::vector<HeadingGoalLink> hlinkSpecs;

  // Progress / termination.
  const ob::PlannerTerminationCondition* ptc = nullptr;
  bool timedOut = false;
  unsigned expensive = 0;

  ob::State* st(int i) { return scratch[i]; }
};

AStar::AStar(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, "wmrnav::AStar"), impl_(std::make_unique<Impl>()) {
  specs_.approximateSolutions = true;
  specs_.directed = true;
  declareParam<double>("resolution", this, &AStar::setResolution, &AStar::getResolution,
                       "0.:0.01:10.");
  declareParam<int>("connectivity", this, &AStar::setConnectivity, &AStar::getConnectivity,
                    "4:4:8");
  declareParam<std::string>("heuristic", this, &AStar::setHeuristic, &AStar::getHeuristic);
  declareParam<double>("weight", this, &AStar::setWeight, &AStar::getWeight, "1.:0.1:10.");
  declareParam<unsigned long>("max_expansions", this, &AStar::setMaxExpansions,
                              &AStar::getMaxExpansions);
  declareParam<bool>("approximate_solutions", this, &AStar::setApproximateSolutions,
                     &AStar::getApproximateSolutions, "0,1");
  declareParam<std::string>("lattice", this, &AStar::setLattice, &AStar::getLattice);
  declareParam<int>("headings", this, &AStar::setHeadings, &AStar::getHeadings, "0:8:32");
  declareParam<bool>("reverse", this, &AStar::setReverse, &AStar::getReverse, "0,1");
  declareParam<double>("reverse_cost", this, &AStar::setReverseCost, &AStar::getReverseCost,
                       "1.:0.1:10.");
  declareParam<double>("turn_cost", this, &AStar::setTurnCost, &AStar::getTurnCost, "0.:0.1:10.");
  addPlannerProgressProperty("expansions INTEGER",
                             [this] { return std::to_string(expansions_.load()); });
  addPlannerProgressProperty("open list size INTEGER",
                             [this] { return std::to_string(openSize_.load()); });
}

AStar::~AStar() {
  for (ob::State* s : impl_->scratch) si_->freeState(s);
}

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
  autoNote_ = choice.note;
  OMPL_INFORM("%s: %s", getName().c_str(), autoNote_.c_str());
  try {
    m.lattice = Lattice::over(bounds, res);
  } catch (const std::exception& e) {
    setup_ = false;
    throw ompl::Exception(std::string("wmrnav::AStar: ") + e.what());
  }
  // Map-derived data (configuration grid, search map) is built by solve() under its
  // termination condition and dropped by clear(): every solve after clear() starts cold.
  m.cgrid.reset();
  m.mapReady = false;
  OMPL_DEBUG("%s: %s path, lattice %d x %d at %g m", getName().c_str(), m.fast ? "fast" : "generic",
             m.lattice.width, m.lattice.height, res);
  if (m.scratch.empty())
    for (int i = 0; i < 4; ++i) m.scratch.push_back(si_->allocState());
  resetCaches();
}

ob::PlannerStatus AStar::fail(ob::PlannerStatus status, const std::string& why) {
  lastFailure_ = why;
  if (status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::ABORT)
    OMPL_INFORM("%s: %s", getName().c_str(), why.c_str());
  else
    OMPL_ERROR("%s: %s", getName().c_str(), why.c_str());
  return status;
}

namespace {
using Vec2 = Eigen::Vector2d;
bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c),
               d4 = orient(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}
bool polygonsOverlap(const Polygon& a, const Polygon& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (b.contains(a[i])) return true;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (a.contains(b[i])) return true;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segmentsCross(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return true;
  return false;
}
}  // namespace

std::string AStar::invalidReason(const ob::State* s) const {
  const Pose2 p = stateToPose(*si_->getStateSpace(), s);
  char at[96];
  std::snprintf(at, sizeof at, "(%.3f, %.3f, %.3f)", p.x, p.y, p.yaw);
  if (!si_->satisfiesBounds(s)) return std::string(at) + " is out of the state space's bounds";
  if (const FootprintValidityChecker* fc = footprintChecker(*si_)) {
    const Scene& sc = fc->scene();
    const Polygon fp = sc.robot.isPoint() ? Polygon() : fc->world().footprint().transformed(p);
    for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
      const bool hit = fp.empty() ? sc.obstacles[i].contains(Vec2(p.x, p.y))
                                  : polygonsOverlap(fp, sc.obstacles[i]);
      if (hit) return std::string("the footprint at ") + at + " hits obstacle " + std::to_string(i);
    }
    if (sc.grid) return std::string("the footprint at ") + at + " hits occupied map cells";
    return std::string("the footprint at ") + at + " is in collision";
  }
  return std::string(at) + " is rejected by the state validity checker";
}

double AStar::lastMapBuildSeconds() const { return impl_->buildSeconds; }

std::uint64_t AStar::exactChecks() const {
  if (impl_->cspace) return impl_->cspace->exactChecks();
  if (impl_->cgrid) return impl_->cgrid->collisionChecks();
  return 0;
}

void AStar::resetCaches() {
  Impl& m = *impl_;
  const std::size_t n = m.lattice.cellCount();
  m.nodeKnown.reset(n);
  m.nodeOk.reset(n);
  m.moveKnown.reset(n);
  m.moveOk.reset(n);
  m.rotCache.clear();
  m.hcache.reset(0);
  m.cgrid.reset();
  m.cspace.reset();
  m.mapReady = false;
}

bool AStar::prepareMap(const ob::PlannerTerminationCondition& ptc) {
  Impl& m = *impl_;
  if (m.mapReady) return true;
  const auto t0 = std::clock();
  const std::size_t n = m.lattice.cellCount();
  if (m.fast && m.se2 && headingLattice_) {
    // The per-heading configuration space: built (resumably) under the ptc.
    const FootprintValidityChecker* fc = footprintChecker(*si_);
    if (!m.cspace)
      m.cspace = std::make_unique<HeadingCSpace>(fc->scene(), fc->worldPtr(), m.lattice, headings_);
    const bool built = m.cspace->build([&ptc] { return ptc(); });
    m.buildSeconds = m.cspace->buildSeconds();
    if (!built) return false;
    m.mapReady = true;
    return true;
  }
  if (m.fast && m.se2 && !footprintChecker(*si_)->scene().robot.isPoint()) {
    // Cell lattice, footprint robot: the same per-heading configuration space with the 8
    // lattice directions (a cell move heads along its direction; rotations are 45 deg sectors).
    const FootprintValidityChecker* fc = footprintChecker(*si_);
    if (!m.cspace)
      m.cspace = std::make_unique<HeadingCSpace>(fc->scene(), fc->worldPtr(), m.lattice, 8);
    const bool built = m.cspace->build([&ptc] { return ptc(); });
    m.buildSeconds = m.cspace->buildSeconds();
    if (!built) return false;
    // Validity is the edge hook's (every move asks the configuration space): an all-free bitmap.
    m.search.setMap(m.lattice.width, m.lattice.height, std::vector<std::uint8_t>(n, 0));
    m.mapReady = true;
    return true;
  }
  if (m.fast) {
    const FootprintValidityChecker* fc = footprintChecker(*si_);
    try {
      m.cgrid = std::make_unique<ConfigurationGrid>(fc->scene(), fc->worldPtr(), m.lattice,
                                                    [&ptc] { return ptc(); });
    } catch (const ConfigurationGrid::Cancelled&) {
      m.cgrid.reset();
      m.buildSeconds = double(std::clock() - t0) / CLOCKS_PER_SEC;
      return false;
    }
    m.search.setMap(m.lattice.width, m.lattice.height, m.cgrid->blockedBitmap());
  } else {
    m.search.setMap(m.lattice.width, m.lattice.height, std::vector<std::uint8_t>(n, 0));
  }
  m.buildSeconds = double(std::clock() - t0) / CLOCKS_PER_SEC;
  m.mapReady = true;
  return true;
}

void AStar::clear() {
  ob::Planner::clear();
  Impl& m = *impl_;
  m.hadSearch = false;
  m.sources.clear();
  m.starts.clear();
  m.goals.clear();
  m.links.clear();
  m.reachedLink.reset();
  m.lastHeading = false;
  m.drives.clear();
  m.hsources.clear();
  m.hlinks.clear();
  m.hlinkSpecs.clear();
  lastBackward_ = 0;
  expansions_ = 0;
  maxOpen_ = 0;
  openSize_ = 0;
  lastLength_ = 0.0;
  lastFailure_.clear();
  // As OMPL's planners: nothing of a previous query survives, validity caches and the
  // map-derived configuration grid included (built again, under the ptc, by the next solve).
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
  const ob::StateSpace& space = *si_->getStateSpace();
  const double res = m.lattice.resolution;
  const Lattice& lat = m.lattice;
  try {
    // ---- goal ------------------------------------------------------------------------------
    const ob::GoalPtr& goal = pdef_->getGoal();
    if (!goal || !goal->hasType(ob::GOAL_REGION)) {
      return fail(ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE,
                  "the goal must be a GoalRegion (GoalState, GoalStates, ...)");
    }
    const auto* region = goal->as<ob::GoalRegion>();
    m.goals.clear();
    m.links.clear();
    m.reachedLink.reset();
    if (goal->hasType(ob::GOAL_SAMPLEABLE_REGION)) {
      const auto* gs = goal->as<ob::GoalSampleableRegion>();
      const unsigned cap = std::min(16u, gs->maxSampleCount());
      unsigned tried = 0;
      std::string why;
      for (unsigned i = 0; i < cap; ++i) {
        gs->sampleGoal(m.st(0));
        ++tried;
        if (si_->satisfiesBounds(m.st(0)) && si_->isValid(m.st(0)))
          m.goals.push_back(stateToPose(space, m.st(0)));
        else if (why.empty())
          why = invalidReason(m.st(0));
      }
      if (tried > 0 && m.goals.empty())
        return fail(ob::PlannerStatus::INVALID_GOAL, "invalid goal: " + why);
    }
    // ---- start -----------------------------------------------------------------------------
    m.starts.clear();
    std::string startWhy = "no start state given";
    for (unsigned i = 0; i < pdef_->getStartStateCount(); ++i) {
      const ob::State* s = pdef_->getStartState(i);
      if (si_->satisfiesBounds(s) && si_->isValid(s))
        m.starts.push_back(stateToPose(space, s));
      else
        startWhy = invalidReason(s);
    }
    if (m.starts.empty())
      return fail(ob::PlannerStatus::INVALID_START, "invalid start: " + startWhy);
    if (!prepareMap(ptc)) {
      return fail(ob::PlannerStatus::TIMEOUT,
                  "time limit reached while building the configuration space (" +
                      std::to_string(m.buildSeconds) + " s)");
    }
    if (m.se2 && headingLattice_) return solveHeading(ptc);
    m.lastHeading = false;

    auto setPose = [&](ob::State* s, const Pose2& p) { poseToState(space, p, s); };
    auto motionOk = [&](const Pose2& a, const Pose2& b) {
      setPose(m.st(2), a);
      setPose(m.st(3), b);
      return si_->checkMotion(m.st(2), m.st(3));
    };
    auto centre = [&](int x, int y, double yaw) {
      const Eigen::Vector2d c = lat.centre(x, y);
      return Pose2(c.x(), c.y(), m.se2 ? yaw : 0.0);
    };
    const bool blockedBitmap = m.fast;  // generic: the bitmap is all free
    auto cellUsable = [&](int x, int y) {
      return lat.inside(x, y) &&
             !(blockedBitmap && m.cgrid &&
               m.cgrid->cellClass(x, y) == ConfigurationGrid::CellClass::Blocked);
    };

    // Sources: the 3 x 3 cells around each start reachable by turning towards the cell centre
    // and driving straight there.
    m.sources.clear();
    std::vector<GridSource> seeds;
    for (const Pose2& s : m.starts) {
      int sx, sy;
      lat.cellOf(s.x, s.y, sx, sy);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = sx + dx, y = sy + dy;
          if (!cellUsable(x, y)) continue;
          const Eigen::Vector2d c = lat.centre(x, y);
          const double dist = std::hypot(c.x() - s.x, c.y() - s.y);
          Impl::Source src;
          src.cell = {x, y};
          if (dist < 1e-9 * res) {
            src.entryYaw = s.yaw;
          } else {
            const double yaw = std::atan2(c.y() - s.y, c.x() - s.x);
            const Pose2 turned(s.x, s.y, m.se2 ? yaw : 0.0);
            if (m.se2 && !motionOk(s, turned)) continue;
            if (!motionOk(turned, centre(x, y, yaw))) continue;
            src.entryYaw = yaw;
          }
          m.sources.push_back(src);
          seeds.push_back({{x, y}, dist / res});
        }
    }
    if (seeds.empty()) {
      return fail(ob::PlannerStatus::INVALID_START,
                  "invalid start: no lattice connection (no collision-free straight move from the "
                  "start to a lattice cell around it; try lattice=heading or a finer resolution)");
    }

    // Goal links: the 3 x 3 cells around each goal sample from which the goal is reached by
    // turning towards it, driving straight and turning to its yaw.
    for (std::size_t gi = 0; gi < m.goals.size(); ++gi) {
      const Pose2& g = m.goals[gi];
      int gx, gy;
      lat.cellOf(g.x, g.y, gx, gy);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = gx + dx, y = gy + dy;
          if (!cellUsable(x, y)) continue;
          const Eigen::Vector2d c = lat.centre(x, y);
          const double dist = std::hypot(g.x - c.x(), g.y - c.y());
          Impl::GoalLink link{{x, y}, static_cast<int>(gi), g.yaw};
          if (dist >= 1e-9 * res) {
            link.yaw = std::atan2(g.y - c.y(), g.x - c.x());
            const Pose2 at(g.x, g.y, m.se2 ? link.yaw : 0.0);
            if (!motionOk(centre(x, y, link.yaw), at)) continue;
            if (m.se2 && !motionOk(at, g)) continue;
          } else if (m.se2) {
            // Zero-length link: only the final turn, checked at goal-test time.
          }
          m.links.push_back(link);
        }
    }

    // ---- validity hooks --------------------------------------------------------------------
    m.ptc = &ptc;
    m.timedOut = false;
    m.expensive = 0;
    auto expensiveCheck = [&]() {
      // Poll the ptc every 16 exact checks: these can cost tens of microseconds each.
      if ((++m.expensive & 15u) == 0 && ptc()) m.timedOut = true;
    };
    auto sourceOf = [&](int x, int y) -> Impl::Source* {
      for (auto& s : m.sources)
        if (s.cell.x == x && s.cell.y == y) return &s;
      return nullptr;
    };
    HeadingCSpace* cs8 = m.cspace.get();  // footprint robot on SE2 (prepareMap)
    std::uint64_t polledAt = cs8 ? cs8->exactChecks() : 0;
    auto pollExact = [&]() {
      // The configuration space runs exact checks inside: poll the ptc every 16 of them.
      if (cs8 && cs8->exactChecks() >= polledAt + 16) {
        polledAt = cs8->exactChecks();
        if (ptc()) m.timedOut = true;
      }
    };
    // Turning in place at (x, y) from the entry heading to heading `yaw`.
    auto turnOk = [&](int x, int y, int dirIn, int dirOut, double yawOut) -> bool {
      if (!m.se2) return true;
      if (dirIn >= 0 && dirOut >= 0) {
        if (dirIn == dirOut) return true;
        if (cs8) {
          const int steps = ((dirOut - dirIn) % 8 + 8) % 8;  // CCW steps; <= 4: CCW (half: CCW)
          bool ok = true;
          if (steps <= 4) {
            for (int k = 0; k < steps && ok; ++k) ok = cs8->turnFree(x, y, (dirIn + k) & 7);
          } else {
            for (int k = 1; k <= 8 - steps && ok; ++k)
              ok = cs8->turnFree(x, y, (dirIn - k + 8) & 7);
          }
          pollExact();
          return ok;
        }
        if (m.fast) {
          if (m.cgrid->cellClass(x, y) == ConfigurationGrid::CellClass::Free) return true;
          expensiveCheck();
          return m.cgrid->rotationFree(x, y, dirIn, dirOut);
        }
        const std::uint64_t key = lat.index(x, y) * 64u + std::uint64_t(dirIn) * 8u + dirOut;
        auto it = m.rotCache.find(key);
        if (it != m.rotCache.end()) return it->second;
        expensiveCheck();
        const bool ok =
            motionOk(centre(x, y, griddir::heading(dirIn)), centre(x, y, griddir::heading(dirOut)));
        m.rotCache.emplace(key, ok);
        return ok;
      }
      // Entry from a start connection (dirIn < 0) or exit to a goal link (dirOut < 0).
      double yawIn = griddir::heading(dirIn >= 0 ? dirIn : 0);
      if (dirIn < 0) {
        const Impl::Source* s = sourceOf(x, y);
        if (!s) return false;
        yawIn = s->entryYaw;
      }
      if (std::abs(angleDiff(yawOut, yawIn)) < 1e-12) return true;
      if (m.fast && m.cgrid && m.cgrid->cellClass(x, y) == ConfigurationGrid::CellClass::Free)
        return true;
      expensiveCheck();
      return motionOk(centre(x, y, yawIn), centre(x, y, yawOut));
    };
    auto moveOk = [&](int x, int y, int d) -> bool {
      if (cs8) {
        const bool ok = cs8->moveFree(x, y, d);
        pollExact();
        return ok;
      }
      if (m.fast) {
        if (m.cgrid->cellClass(x, y) == ConfigurationGrid::CellClass::Free &&
            m.cgrid->cellClass(x + griddir::kDx[d], y + griddir::kDy[d]) ==
                ConfigurationGrid::CellClass::Free)
          return true;
        expensiveCheck();
        return m.cgrid->moveFree(x, y, d);
      }
      const std::size_t i = lat.index(x, y);
      const std::uint8_t bit = static_cast<std::uint8_t>(1u << d);
      if (m.moveKnown[i] & bit) return (m.moveOk[i] & bit) != 0;
      const int nx = x + griddir::kDx[d], ny = y + griddir::kDy[d];
      const std::size_t j = lat.index(nx, ny);
      const std::uint8_t nbit = static_cast<std::uint8_t>(m.se2 ? (1u << d) : 1u);
      bool ok;
      if (m.nodeKnown[j] & nbit) {
        ok = (m.nodeOk[j] & nbit) != 0;
      } else {
        expensiveCheck();
        setPose(m.st(1), centre(nx, ny, griddir::heading(d)));
        ok = si_->isValid(m.st(1));
        m.nodeKnown[j] |= nbit;
        if (ok) m.nodeOk[j] |= nbit;
      }
      if (ok) {
        expensiveCheck();
        ok = motionOk(centre(x, y, griddir::heading(d)), centre(nx, ny, griddir::heading(d)));
      }
      m.moveKnown[i] |= bit;
      if (ok) m.moveOk[i] |= bit;
      return ok;
    };
    auto hook = [&](int x, int y, int dirIn, int dirOut, double base) -> double {
      if (m.timedOut) return kInf;
      if (!turnOk(x, y, dirIn, dirOut, griddir::heading(dirOut))) return kInf;
      if (!moveOk(x, y, dirOut)) return kInf;
      return base;
    };
    auto isGoalCell = [&](int x, int y, int dirIn) -> bool {
      if (m.timedOut) return false;
      for (const auto& l : m.links) {
        if (l.cell.x != x || l.cell.y != y) continue;
        const Eigen::Vector2d c = lat.centre(x, y);
        const Pose2& g = m.goals[l.goal];
        const bool zero = std::hypot(g.x - c.x(), g.y - c.y()) < 1e-9 * res;
        if (turnOk(x, y, dirIn, -1, zero ? g.yaw : l.yaw)) {
          m.reachedLink = l;
          return true;
        }
      }
      double yaw = 0.0;
      if (dirIn >= 0)
        yaw = griddir::heading(dirIn);
      else if (const Impl::Source* s = sourceOf(x, y))
        yaw = s->entryYaw;
      setPose(m.st(1), centre(x, y, yaw));
      return region->isSatisfied(m.st(1));
    };

    // ---- search ----------------------------------------------------------------------------
    SearchParams p;
    p.connectivity = connectivity_;
    p.heuristic = static_cast<GridHeuristic>(heuristic_);
    p.weight = weight_;
    p.maxExpansions = maxExpansions_;
    p.checkInterval = 128;
    p.terminate = [&] { return m.timedOut || ptc(); };
    p.progress = [&](std::uint64_t e, std::size_t open) {
      expansions_ = e;
      openSize_ = open;
    };
    GridCell target{0, 0};
    if (m.goals.size() == 1) {
      lat.cellOf(m.goals[0].x, m.goals[0].y, target.x, target.y);
      // Nodes within the region's threshold, and the goal links up to one diagonal step from
      // the target cell, satisfy the goal test: keep h admissible for them.
      p.hOffset = std::max(0.0, region->getThreshold()) / res + griddir::kSqrt2;
    } else {
      if (p.heuristic != GridHeuristic::Zero)
        OMPL_INFORM("%s: goal is not a single state; searching with the zero heuristic",
                    getName().c_str());
      p.heuristic = GridHeuristic::Zero;
    }
    expansions_ = 0;
    openSize_ = 0;
    CellSearchResult r;
    const bool plain = m.fast && m.cgrid && m.cgrid->exact();  // point robot on its own grid
    if (plain)
      r = m.search.search(seeds, target, p, NoEdgeHook{}, goalTest(isGoalCell));
    else
      r = m.search.search(seeds, target, p, edgeHook(hook), goalTest(isGoalCell));
    m.hadSearch = true;
    expansions_ = r.expansions;
    maxOpen_ = r.maxOpenSize;
    openSize_ = 0;

    const bool found = r.found() && !m.timedOut;
    ob::PlannerStatus failStatus = (m.timedOut || r.status == SearchStatus::Terminated)
                                       ? ob::PlannerStatus::TIMEOUT
                                       : ob::PlannerStatus::ABORT;
    if (!found) {
      const std::string n = std::to_string(r.expansions);
      const std::string why =
          m.timedOut || r.status == SearchStatus::Terminated
              ? "time limit reached after " + n + " expansions"
          : r.status == SearchStatus::ExpansionLimit
              ? "max_expansions reached (" + n + " expansions)"
              : "no path on the cell lattice: search exhausted after " + n + " expansions" +
                    (m.se2 ? " (the cell lattice turns on the spot at cell centres; try "
                             "lattice=heading, which drives and reverses along the heading, or a "
                             "finer resolution)"
                           : " (try a finer resolution)");
      if (!(approximate_ && !r.path.empty())) return fail(failStatus, why);
      lastFailure_ = why;
    }

    // ---- path ------------------------------------------------------------------------------
    const std::vector<GridCell>& cells = r.path;
    const Impl::Source* src = sourceOf(cells.front().x, cells.front().y);
    if (!src) {
      return fail(ob::PlannerStatus::CRASH, "internal error: path does not begin at a source");
    }
    // The start that produced this source: the nearest one.
    Pose2 start = m.starts.front();
    {
      const Eigen::Vector2d c = lat.centre(src->cell.x, src->cell.y);
      double best = kInf;
      for (const Pose2& s : m.starts) {
        const double d = std::hypot(c.x() - s.x, c.y() - s.y);
        if (d < best) {
          best = d;
          start = s;
        }
      }
    }
    std::vector<Pose2> poses;
    auto push = [&](const Pose2& q) { appendPose(poses, q, m.se2); };
    push(start);
    double yaw = src->entryYaw;
    push(Pose2(start.x, start.y, m.se2 ? yaw : 0.0));
    push(centre(cells.front().x, cells.front().y, yaw));
    for (std::size_t i = 1; i < cells.size(); ++i) {
      const int d = stepDir(cells[i - 1], cells[i]);
      yaw = griddir::heading(d);
      push(centre(cells[i - 1].x, cells[i - 1].y, yaw));
      push(centre(cells[i].x, cells[i].y, yaw));
    }
    bool exact = false;
    double difference = r.closestDistance * res;
    if (found && m.reachedLink && m.reachedLink->cell == cells.back()) {
      const Pose2& g = m.goals[m.reachedLink->goal];
      push(centre(cells.back().x, cells.back().y, m.reachedLink->yaw));
      push(Pose2(g.x, g.y, m.se2 ? m.reachedLink->yaw : 0.0));
      push(g);
      exact = true;
    } else if (found) {
      exact = true;  // a lattice node inside the goal region
    }
    // Merge straight runs (same heading, no turn): the union of the cell moves.
    const std::vector<Pose2> merged = mergeStraightRuns(poses, m.se2, res);
    return submitPath(poses, merged, exact, difference);
  } catch (const std::exception& e) {
    return fail(ob::PlannerStatus::CRASH, std::string("internal error: ") + e.what());
  }
}

ob::PlannerStatus AStar::submitPath(const std::vector<Pose2>& poses,
                                    const std::vector<Pose2>& merged, bool exact,
                                    double difference) {
  const ob::StateSpace& space = *si_->getStateSpace();
  auto toPath = [&](const std::vector<Pose2>& ps) {
    auto path = std::make_shared<og::PathGeometric>(si_);
    ob::State* s = si_->allocState();
    for (const Pose2& q : ps) {
      poseToState(space, q, s);
      path->append(s);
    }
    si_->freeState(s);
    return path;
  };
  // Independent verification with the SpaceInformation (the same checks any user would run).
  auto verified = [&](og::PathGeometric& path) {
    const auto& states = path.getStates();
    for (std::size_t i = 0; i < states.size(); ++i) {
      if (!si_->isValid(states[i])) return false;
      if (i > 0 && !si_->checkMotion(states[i - 1], states[i])) return false;
    }
    return true;
  };
  std::shared_ptr<og::PathGeometric> path = toPath(merged);
  if (!verified(*path)) {
    path = toPath(poses);  // a validator that samples may judge merged segments differently
    if (!verified(*path)) {
      return fail(ob::PlannerStatus::ABORT,
                  "internal error: the lattice path failed verification with si->checkMotion; "
                  "no path returned");
    }
  }
  lastLength_ = 0.0;
  lastBackward_ = 0;
  for (std::size_t i = 1; i < merged.size(); ++i) {
    const double dx = merged[i].x - merged[i - 1].x, dy = merged[i].y - merged[i - 1].y;
    lastLength_ += std::hypot(dx, dy);
    if (std::cos(merged[i - 1].yaw) * dx + std::sin(merged[i - 1].yaw) * dy < -1e-12)
      ++lastBackward_;
  }
  if (exact) {
    lastFailure_.clear();
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  pdef_->addSolutionPath(path, true, difference, getName());
  OMPL_INFORM("%s: approximate solution, %g m from the goal", getName().c_str(), difference);
  return ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

void AStar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  const Impl& m = *impl_;
  if (!m.hadSearch) return;
  const ob::StateSpace& space = *si_->getStateSpace();
  const Lattice& lat = m.lattice;
  if (m.lastHeading) {
    // Vertices: the starts, then every expanded (cell, heading) state; edges: parent -> state,
    // and start -> state for states entered through a start connection.
    const HeadingSet& hs = m.hsearch.headings();
    std::vector<ob::State*> owned;
    std::vector<unsigned> startIdx;
    for (const Pose2& s : m.starts) {
      ob::State* st = si_->allocState();
      poseToState(space, s, st);
      owned.push_back(st);
      startIdx.push_back(data.addStartVertex(ob::PlannerDataVertex(st)));
    }
    std::unordered_map<std::size_t, unsigned> vertexOf;
    std::vector<std::tuple<HeadingState, HeadingState, int>> expanded;
    m.hsearch.forEachExpanded([&](const HeadingState& s, const HeadingState& parent, int src) {
      expanded.emplace_back(s, parent, src);
    });
    for (const auto& [s, parent, src] : expanded) {
      const Eigen::Vector2d c = lat.centre(s.x, s.y);
      ob::State* st = si_->allocState();
      poseToState(space, Pose2(c.x(), c.y(), hs.yaw(s.h)), st);
      owned.push_back(st);
      vertexOf[m.hsearch.index(s)] = data.addVertex(ob::PlannerDataVertex(st));
    }
    for (const auto& [s, parent, src] : expanded) {
      const unsigned v = vertexOf.at(m.hsearch.index(s));
      if (src >= 0) {
        const std::size_t i = static_cast<std::size_t>(src);
        data.addEdge(startIdx[i < m.hsources.size() ? m.hsources[i].start : 0], v);
      } else {
        auto it = vertexOf.find(m.hsearch.index(parent));
        if (it != vertexOf.end()) data.addEdge(it->second, v);
      }
    }
    data.decoupleFromPlanner();
    for (ob::State* s : owned) si_->freeState(s);
    data.properties["expansions INTEGER"] = std::to_string(expansions_.load());
    return;
  }
  std::vector<ob::State*> owned;
  std::unordered_map<std::size_t, unsigned> vertexOf;
  std::vector<std::pair<GridCell, GridCell>> expanded;
  m.search.forEachExpanded([&](GridCell c, GridCell parent) { expanded.push_back({c, parent}); });
  // Start vertices first.
  std::vector<unsigned> startIdx;
  for (const Pose2& s : m.starts) {
    ob::State* st = si_->allocState();
    poseToState(space, s, st);
    owned.push_back(st);
    startIdx.push_back(data.addStartVertex(ob::PlannerDataVertex(st)));
  }
  for (const auto& [c, parent] : expanded) {
    const int d = c == parent ? -1 : stepDir(parent, c);
    const Eigen::Vector2d p = lat.centre(c.x, c.y);
    ob::State* st = si_->allocState();
    poseToState(space, Pose2(p.x(), p.y(), d >= 0 ? griddir::heading(d) : 0.0), st);
    owned.push_back(st);
    vertexOf[lat.index(c.x, c.y)] = data.addVertex(ob::PlannerDataVertex(st));
  }
  for (const auto& [c, parent] : expanded) {
    const unsigned v = vertexOf.at(lat.index(c.x, c.y));
    if (c == parent) {
      // A source: connected to the nearest start.
      std::size_t best = 0;
      double bd = kInf;
      const Eigen::Vector2d p = lat.centre(c.x, c.y);
      for (std::size_t i = 0; i < m.starts.size(); ++i) {
        const double dd = std::hypot(p.x() - m.starts[i].x, p.y() - m.starts[i].y);
        if (dd < bd) {
          bd = dd;
          best = i;
        }
      }
      data.addEdge(startIdx[best], v);
    } else {
      data.addEdge(vertexOf.at(lat.index(parent.x, parent.y)), v);
    }
  }
  if (m.reachedLink) {
    auto it = vertexOf.find(lat.index(m.reachedLink->cell.x, m.reachedLink->cell.y));
    if (it != vertexOf.end()) data.tagState(data.getVertex(it->second).getState(), 1);
  }
  // PlannerData keeps pointers; let it own copies so ours can go.
  data.decoupleFromPlanner();
  for (ob::State* s : owned) si_->freeState(s);
  data.properties["expansions INTEGER"] = std::to_string(expansions_.load());
}

ob::PlannerStatus AStar::solveHeading(const ob::PlannerTerminationCondition& ptc) {
  Impl& m = *impl_;
  const ob::StateSpace& space = *si_->getStateSpace();
  const Lattice& lat = m.lattice;
  const double res = lat.resolution;
  const auto* region = pdef_->getGoal()->as<ob::GoalRegion>();
  try {
    m.hsearch.setSize(lat.width, lat.height, headings_);
    const HeadingSet& hs = m.hsearch.headings();
    if (m.hcache.size() != m.hsearch.stateCount()) m.hcache.reset(m.hsearch.stateCount());
    m.lastHeading = true;
    m.drives.clear();
    m.hsources.clear();
    m.hlinks.clear();
    m.hlinkSpecs.clear();
    lastBackward_ = 0;

    auto setPose = [&](ob::State* s, const Pose2& p) { poseToState(space, p, s); };
    auto motionOk = [&](const Pose2& a, const Pose2& b) {
      setPose(m.st(2), a);
      setPose(m.st(3), b);
      return si_->checkMotion(m.st(2), m.st(3));
    };
    auto statePose = [&](const HeadingState& s) {
      const Eigen::Vector2d c = lat.centre(s.x, s.y);
      return Pose2(c.x(), c.y(), hs.yaw(s.h));
    };
    auto cellPose = [&](int x, int y, double yaw) {
      const Eigen::Vector2d c = lat.centre(x, y);
      return Pose2(c.x(), c.y(), yaw);
    };
    HeadingCSpace* cs = m.fast ? m.cspace.get() : nullptr;
    // A connection candidate: inside, and (fast path) not Blocked at every heading.
    auto cellUsable = [&](int x, int y) {
      if (!lat.inside(x, y)) return false;
      if (!cs) return true;
      for (int h = 0; h < hs.size(); ++h)
        if (cs->poseClass(x, y, h) != HeadingCSpace::Class::Blocked) return true;
      return false;
    };
    std::uint64_t polledAt = cs ? cs->exactChecks() : 0;
    auto pollExact = [&]() {
      // The configuration space runs exact checks inside: poll the ptc every 16 of them.
      if (cs && cs->exactChecks() >= polledAt + 16) {
        polledAt = cs->exactChecks();
        if (ptc()) m.timedOut = true;
      }
    };
    m.ptc = &ptc;
    m.timedOut = false;
    m.expensive = 0;
    auto expensiveCheck = [&]() {
      // Poll the ptc every 16 exact checks: these can cost tens of microseconds each.
      if ((++m.expensive & 15u) == 0 && ptc()) m.timedOut = true;
    };
    const double tc = turnCost_ / res;  // cell units per rad
    const double rc = reverseCost_;
    // Tie-break (secondary key only): 1 m of backward travel weighs like 0.1 rad of turning.
    const double reverseTie = 0.1 * res;  // rad per cell

    // ---- lattice moves ---------------------------------------------------------------------
    auto nodeValid = [&](const HeadingState& s) -> bool {  // generic path
      std::uint8_t& c = m.hcache[m.hsearch.index(s)];
      if (c & kNodeKnown) return (c & kNodeOk) != 0;
      expensiveCheck();
      setPose(m.st(1), statePose(s));
      const bool ok = si_->isValid(m.st(1));
      c |= kNodeKnown | (ok ? kNodeOk : 0);
      return ok;
    };
    // One step forward from a (backward moves are the same segment from the other end).
    // The exact check of the motion a -> b, cached in a's bits (known, ok).
    auto cachedMotion = [&](const HeadingState& a, const HeadingState& b, std::uint8_t known,
                            std::uint8_t okBit) -> bool {
      std::uint8_t& c = m.hcache[m.hsearch.index(a)];
      if (c & known) return (c & okBit) != 0;
      bool ok = nodeValid(a) && nodeValid(b);
      if (ok) {
        expensiveCheck();
        ok = motionOk(statePose(a), statePose(b));
      }
      c |= known | (ok ? okBit : 0);
      return ok;
    };
    auto segmentFree = [&](const HeadingState& a) -> bool {
      if (cs) {
        const bool ok = cs->moveFree(a.x, a.y, a.h);
        pollExact();
        return ok;
      }
      const HeadingState b = m.hsearch.apply(a, HeadingMove::Forward);
      if (!lat.inside(a.x, a.y) || !lat.inside(b.x, b.y)) return false;
      return cachedMotion(a, b, kFwdKnown, kFwdOk);
    };
    // Turning in place from a.h to the next heading (CCW).
    auto rotationFree = [&](const HeadingState& a) -> bool {
      if (cs) {
        const bool ok = cs->turnFree(a.x, a.y, a.h);
        pollExact();
        return ok;
      }
      return cachedMotion(a, HeadingState{a.x, a.y, hs.next(a.h)}, kRotKnown, kRotOk);
    };
    HeadingSearchCallbacks cb;
    cb.moveValid = [&](const HeadingState& s, HeadingMove mv) -> bool {
      if (m.timedOut) return false;
      switch (mv) {
        case HeadingMove::Forward:
          return segmentFree(s);
        case HeadingMove::Backward:
          return segmentFree(m.hsearch.apply(s, HeadingMove::Backward));
        case HeadingMove::TurnLeft:
          return rotationFree(s);
        case HeadingMove::TurnRight:
          return rotationFree(HeadingState{s.x, s.y, hs.prev(s.h)});
      }
      return false;
    };
    // A turn in place at a cell centre between two yaws (connections).
    // The turn's arc lies in lattice turn sectors that the configuration space's layers prove
    // free (no exact check). SE2 interpolation turns the shorter way; a half turn is left to the
    // exact check.
    auto turnLayersFree = [&](int x, int y, double from, double to) -> bool {
      if (!cs) return false;
      const double delta = angleDiff(to, from);
      if (std::abs(delta) >= kPi - 1e-9) return false;
      int lo, hi;
      hs.bracket(from, lo, hi);
      if (delta > 0.0) {
        double covered = -std::abs(angleDiff(from, hs.yaw(lo)));
        for (int h = lo; covered < delta - 1e-12; h = hs.next(h)) {
          if (cs->turnClass(x, y, h) != HeadingCSpace::Class::Free) return false;
          covered += hs.turnAngle(h);
        }
      } else {
        double covered = -std::abs(angleDiff(hs.yaw(hi), from));
        for (int h = hi; covered < -delta - 1e-12;) {
          const int q = hs.prev(h);
          if (cs->turnClass(x, y, q) != HeadingCSpace::Class::Free) return false;
          covered += hs.turnAngle(q);
          h = q;
        }
      }
      return true;
    };
    auto turnOk = [&](int x, int y, double from, double to) {
      if (std::abs(angleDiff(to, from)) < 1e-12) return true;
      if (turnLayersFree(x, y, from, to)) return true;
      expensiveCheck();
      return motionOk(cellPose(x, y, from), cellPose(x, y, to));
    };
    auto driveOk = [&](Impl::Drive& d) {
      if (d.known == 0) {
        bool ok = true;
        for (const auto& [p, q] : {std::make_pair(d.a, d.b), std::make_pair(d.b, d.c)}) {
          if (!ok) break;
          if (std::abs(p.x - q.x) < 1e-12 && std::abs(p.y - q.y) < 1e-12 &&
              std::abs(angleDiff(p.yaw, q.yaw)) < 1e-12)
            continue;
          expensiveCheck();
          ok = motionOk(p, q);
        }
        d.known = ok ? 1 : -1;
      }
      return d.known > 0;
    };

    // ---- start and goal connections --------------------------------------------------------
    // Cells around p and along its heading line (centres within one cell of it, up to
    // kLineReach ahead and behind); `line` tells which.
    auto connectionCells = [&](const Pose2& p, std::vector<std::pair<GridCell, bool>>& out) {
      out.clear();
      std::unordered_set<std::size_t> seen;
      int px, py;
      lat.cellOf(p.x, p.y, px, py);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (cellUsable(px + dx, py + dy) && seen.insert(lat.index(px + dx, py + dy)).second)
            out.push_back({{px + dx, py + dy}, false});
      const double ux = std::cos(p.yaw), uy = std::sin(p.yaw);
      int x0, y0, x1, y1;
      lat.cellOf(p.x - kLineReach * std::abs(ux) - res, p.y - kLineReach * std::abs(uy) - res, x0,
                 y0);
      lat.cellOf(p.x + kLineReach * std::abs(ux) + res, p.y + kLineReach * std::abs(uy) + res, x1,
                 y1);
      x0 = std::max(x0, 0);
      y0 = std::max(y0, 0);
      x1 = std::min(x1, lat.width - 1);
      y1 = std::min(y1, lat.height - 1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const Eigen::Vector2d c = lat.centre(x, y);
          const double vx = c.x() - p.x, vy = c.y() - p.y;
          const double along = vx * ux + vy * uy, perp = std::abs(vx * uy - vy * ux);
          if (std::abs(along) > kLineReach || perp > res * (1.0 + 1e-9)) continue;
          if (cellUsable(x, y) && seen.insert(lat.index(x, y)).second)
            out.push_back({{x, y}, true});
        }
    };
    std::vector<HeadingSource> sources;
    std::vector<std::pair<GridCell, bool>> cells;
    for (std::size_t si = 0; si < m.starts.size(); ++si) {
      const Pose2& s = m.starts[si];
      connectionCells(s, cells);
      for (const auto& [cell, line] : cells) {
        const Eigen::Vector2d c = lat.centre(cell.x, cell.y);
        const double d = std::hypot(c.x() - s.x, c.y() - s.y);
        std::vector<std::pair<double, bool>> options;  // (drive yaw, backward)
        if (d < 1e-9 * res) {
          options.push_back({s.yaw, false});
        } else {
          const double fwd = std::atan2(c.y() - s.y, c.x() - s.x), bwd = wrapAngle(fwd + kPi);
          const double rf = std::abs(angleDiff(fwd, s.yaw)), rb = std::abs(angleDiff(bwd, s.yaw));
          // Around the start both ways; along the heading line the smaller turn only.
          if (!reverse_ || !line || rf <= rb) options.push_back({fwd, false});
          if (reverse_ && (!line || rb < rf)) options.push_back({bwd, true});
        }
        for (const auto& [yaw, backward] : options) {
          const int drive = static_cast<int>(m.drives.size());
          m.drives.push_back({s, Pose2(s.x, s.y, yaw), Pose2(c.x(), c.y(), yaw), 0});
          int lo, hi;
          hs.bracket(yaw, lo, hi);
          const std::vector<int> hsList =
              lo == hi ? std::vector<int>{lo} : std::vector<int>{lo, hi};
          for (int h : hsList) {
            const double turn =
                std::abs(angleDiff(yaw, s.yaw)) + std::abs(angleDiff(hs.yaw(h), yaw));
            sources.push_back({{cell.x, cell.y, h},
                               d / res * (backward ? rc : 1.0) + tc * turn,
                               turn + (backward ? d / res * reverseTie : 0.0)});
            m.hsources.push_back({static_cast<int>(si), drive, {cell.x, cell.y, h}});
          }
        }
      }
    }
    for (std::size_t gi = 0; gi < m.goals.size(); ++gi) {
      const Pose2& g = m.goals[gi];
      connectionCells(g, cells);
      for (const auto& [cell, line] : cells) {
        const Eigen::Vector2d c = lat.centre(cell.x, cell.y);
        const double d = std::hypot(g.x - c.x(), g.y - c.y());
        std::vector<std::pair<double, bool>> options;
        if (d < 1e-9 * res) {
          options.push_back({g.yaw, false});
        } else {
          const double fwd = std::atan2(g.y - c.y(), g.x - c.x()), bwd = wrapAngle(fwd + kPi);
          const double rf = std::abs(angleDiff(g.yaw, fwd)), rb = std::abs(angleDiff(g.yaw, bwd));
          if (!reverse_ || !line || rf <= rb) options.push_back({fwd, false});
          if (reverse_ && (!line || rb < rf)) options.push_back({bwd, true});
        }
        for (const auto& [yaw, backward] : options) {
          const int drive = static_cast<int>(m.drives.size());
          m.drives.push_back({Pose2(c.x(), c.y(), yaw), Pose2(g.x, g.y, yaw), g, 0});
          const double turn = std::abs(angleDiff(g.yaw, yaw));
          m.hlinkSpecs.push_back({cell.x, cell.y, yaw, d / res * (backward ? rc : 1.0) + tc * turn,
                                  turn + (backward ? d / res * reverseTie : 0.0)});
          m.hlinks.push_back({static_cast<int>(gi), drive});
        }
      }
    }
    cb.sourceValid = [&](std::size_t i) -> bool {
      if (m.timedOut) return false;
      const Impl::HSource& src = m.hsources[i];
      Impl::Drive& d = m.drives[src.drive];
      if (!driveOk(d)) return false;
      return turnOk(src.state.x, src.state.y, d.c.yaw, hs.yaw(src.state.h));
    };
    cb.linkValid = [&](const HeadingState& s, std::size_t k) -> bool {
      if (m.timedOut) return false;
      Impl::Drive& d = m.drives[m.hlinks[k].drive];
      // The drive first: it is shared by the link's headings and cached.
      return driveOk(d) && turnOk(s.x, s.y, hs.yaw(s.h), d.a.yaw);
    };
    cb.isGoal = [&](const HeadingState& s) -> bool {
      if (m.timedOut) return false;
      setPose(m.st(1), statePose(s));
      return region->isSatisfied(m.st(1));
    };

    // ---- search ----------------------------------------------------------------------------
    SearchParams p;
    p.headings = headings_;
    p.reverse = reverse_;
    p.reverseCost = reverseCost_;
    p.turnCost = tc;
    p.reverseTieBreak = reverseTie;
    p.heuristic = static_cast<GridHeuristic>(heuristic_);
    p.weight = weight_;
    p.maxExpansions = maxExpansions_;
    p.checkInterval = 128;
    p.terminate = [&] { return m.timedOut || ptc(); };
    p.progress = [&](std::uint64_t e, std::size_t open) {
      expansions_ = e;
      openSize_ = open;
    };
    if (m.goals.size() == 1) {
      p.hasGoalPoint = true;
      p.goalX = (m.goals[0].x - lat.origin.x()) / res - 0.5;
      p.goalY = (m.goals[0].y - lat.origin.y()) / res - 0.5;
      p.goalRadius = std::max(0.0, region->getThreshold()) / res;
    } else if (p.heuristic != GridHeuristic::Zero) {
      OMPL_INFORM("%s: goal is not a single state; searching with the zero heuristic",
                  getName().c_str());
    }
    expansions_ = 0;
    openSize_ = 0;
    const HeadingSearchResult r = m.hsearch.search(sources, m.hlinkSpecs, p, cb);
    m.hadSearch = true;
    expansions_ = r.expansions;
    maxOpen_ = r.maxOpenSize;
    openSize_ = 0;

    const bool found = r.found() && !m.timedOut;
    const bool timeout = m.timedOut || r.status == SearchStatus::Terminated;
    ob::PlannerStatus failStatus = timeout ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
    if (!found) {
      const std::string n = std::to_string(r.expansions);
      std::string why;
      if (timeout) {
        why = "time limit reached after " + n + " expansions";
      } else if (r.status == SearchStatus::ExpansionLimit) {
        why = "max_expansions reached (" + n + " expansions)";
      } else if (r.status == SearchStatus::InvalidStart) {
        why =
            "invalid start: no lattice connection (every straight move from the start to the "
            "lattice cells around it and along its heading collides; try a finer resolution)";
        failStatus = ob::PlannerStatus::INVALID_START;
      } else {
        why = "no path on the heading lattice: search exhausted after " + n + " expansions" +
              (headings_ < 32 ? " (try headings=32 or a finer resolution)"
                              : " (try a finer resolution)");
      }
      if (!(approximate_ && !r.path.empty() && r.source >= 0)) return fail(failStatus, why);
      lastFailure_ = why;
    }

    // ---- path ------------------------------------------------------------------------------
    const Impl::HSource& src = m.hsources.at(static_cast<std::size_t>(r.source));
    const Impl::Drive& sd = m.drives[src.drive];
    std::vector<Pose2> poses;
    appendPose(poses, sd.a, true);
    appendPose(poses, sd.b, true);
    appendPose(poses, sd.c, true);
    for (const HeadingState& s : r.path) appendPose(poses, statePose(s), true);
    bool exact = false;
    if (found && r.link >= 0) {
      const Impl::Drive& gd = m.drives[m.hlinks[static_cast<std::size_t>(r.link)].drive];
      appendPose(poses, gd.a, true);
      appendPose(poses, gd.b, true);
      appendPose(poses, gd.c, true);
      exact = true;
    } else if (found) {
      exact = true;  // a lattice state inside the goal region
    }
    const std::vector<Pose2> merged = mergeStraightRuns(poses, true, res);
    return submitPath(poses, merged, exact, r.closestDistance * res);
  } catch (const std::exception& e) {
    return fail(ob::PlannerStatus::CRASH, std::string("internal error: ") + e.what());
  }
}

}  // namespace wmrnav
