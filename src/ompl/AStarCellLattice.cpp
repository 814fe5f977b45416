// wmrnav::AStar on the cell lattice: A* over cells (8 directions) or, any_angle, Lazy Theta*
// over them (AnyAngleCellSearch.h); the robot heads along each move and turns in place at cell
// centres (AStar.h). Validity: LatticeValidity.
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <functional>
#include <limits>
#include <typeinfo>
#include <unordered_map>

#include "AStarImpl.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/LatticeConnections.h"
#include "wmrnav/ompl/StateConversion.h"
#include "wmrnav/planning/AnyAngleCellSearch.h"

namespace ob = ompl::base;

namespace wmrnav {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The lattice direction whose heading is exactly yaw, or -1.
int latticeDirOfYaw(double yaw) {
  for (int d = 0; d < 8; ++d)
    if (griddir::heading(d) == yaw) return d;
  return -1;
}

/// Taut ends of an any-angle path given as corners K (K[0] the start, K.back() the goal when
/// `goalYaw`, else the last cell), driven as turn in place, straight segment, turn in place.
/// The search's sources are the cells around the start (the start is off the lattice), so the
/// path begins with a stub to the source's centre and bends there, and ends with a goal link
/// the same way: Theta* proper has the start as its root. Here the start gets its own line of
/// sight to later corners, and the goal from earlier ones, each candidate's exact motions (turn,
/// drive, turn at the far end into the next segment, as the path will hold them) checked by
/// `free`, farther only while the nearer one passed. Result: the start drives straight to K[a],
/// K[b] straight to the goal (a = 1, b = K.size() - 2: nothing pulled; b = 0: start to goal).
/// `heading(i)` is the unpulled segment K[i] -> K[i + 1]'s heading.
void pullEndsTaut(const std::vector<Eigen::Vector2d>& K, double startYaw, const double* goalYaw,
                  bool se2, const std::function<double(std::size_t)>& heading,
                  const std::function<bool(const Pose2&, const Pose2&)>& free, std::size_t& a,
                  std::size_t& b) {
  const std::size_t n = K.size();
  a = 1;
  b = n - 2;
  if (n < 3) return;
  auto pose = [se2](const Eigen::Vector2d& p, double yaw) {
    return Pose2(p.x(), p.y(), se2 ? yaw : 0.0);
  };
  // Turn at `from` from yaw `in`, drive to `to`, turn there to `out` (nullptr: no turn).
  auto drivable = [&](const Eigen::Vector2d& from, double in, const Eigen::Vector2d& to,
                      const double* out) {
    if ((to - from).norm() < 1e-9) return false;
    const double h = std::atan2(to.y() - from.y(), to.x() - from.x());
    std::vector<Pose2> ps;
    appendLatticePose(ps, pose(from, in), se2);
    appendLatticePose(ps, pose(from, h), se2);
    appendLatticePose(ps, pose(to, h), se2);
    if (out) appendLatticePose(ps, pose(to, *out), se2);
    for (std::size_t i = 1; i < ps.size(); ++i)
      if (!free(ps[i - 1], ps[i])) return false;
    return true;
  };
  // Start: K[j] for j = 2, 3, ...; the goal itself only with its yaw (a region's cell keeps the
  // heading its goal test saw).
  const std::size_t lastStartTarget = goalYaw ? n - 1 : n - 2;
  for (std::size_t j = 2; j <= lastStartTarget; ++j) {
    const double out = j == n - 1 ? *goalYaw : heading(j);
    if (!drivable(K[0], startYaw, K[j], &out)) break;
    a = j;
  }
  if (a == n - 1) {  // straight from the start to the goal
    b = 0;
    return;
  }
  if (!goalYaw) return;
  // Goal: from K[j], j = b - 1, ..., a, then the start itself.
  for (std::size_t j = n - 3;; --j) {
    if (j < a && j != 0) j = 0;
    double in = startYaw;  // the heading the path arrives at K[j] with
    if (j > a)
      in = heading(j - 1);
    else if (j == a)
      in = a == 1 ? heading(0) : std::atan2(K[a].y() - K[0].y(), K[a].x() - K[0].x());
    if (!drivable(K[j], in, K[n - 1], goalYaw)) break;
    b = j;
    if (j == 0) break;
  }
}
}  // namespace

ob::PlannerStatus AStar::solveCell(const ob::PlannerTerminationCondition& ptc,
                                   const ob::GoalRegion* region, const Lattice& lat,
                                   LatticeValidity& v, CellLatticeSearch& search, bool last,
                                   bool& finer) {
  Impl& m = *impl_;
  const ob::StateSpace& space = *si_->getStateSpace();
  const double res = lat.resolution;
  m.lastHeading = false;
  finer = false;
  auto centre = [&](int x, int y, double yaw) {
    const Eigen::Vector2d c = lat.centre(x, y);
    return Pose2(c.x(), c.y(), m.se2 ? yaw : 0.0);
  };
  const LatticeConnections conn(lat, [&](int x, int y) { return v.cellUsable(x, y); });

  // Sources: the 3 x 3 cells around each start reachable by turning towards the cell centre
  // and driving straight there. With a plain validity checker (lazy search) a source's motions
  // are checked when the search pops it, as its moves are (most sources are never popped).
  const bool lazy = !v.fast();
  auto sourceMotions = [&](const Impl::Source& src) {
    const Pose2& s = src.start;
    const Pose2 turned(s.x, s.y, m.se2 ? src.entryYaw : 0.0);
    return (!m.se2 || v.motion(s, turned)) &&
           v.motion(turned, centre(src.cell.x, src.cell.y, src.entryYaw));
  };
  m.sources.clear();
  std::vector<GridSource> seeds;
  // Up to the 3 x 3 cells per start (goal): no reallocation chains in a small solve.
  m.sources.reserve(9 * m.starts.size());
  seeds.reserve(9 * m.starts.size());
  for (const Pose2& s : m.starts) {
    for (const LatticeConnection& c :
         conn.connections(s, LatticeConnections::Side::Start, false, 0.0, m.se2)) {
      Impl::Source src{c.cell, c.yaw, s, c.distance, 1};
      if (c.distance >= 1e-9 * res) {
        if (lazy)
          src.known = 0;
        else if (!sourceMotions(src))
          continue;
      }
      m.sources.push_back(src);
      seeds.push_back({c.cell, c.distance / res});
    }
  }
  auto noConnection = [&] {
    if (!last) {
      finer = true;  // a coarse level: try the next finer one
      return ob::PlannerStatus(ob::PlannerStatus::ABORT);
    }
    return fail(ob::PlannerStatus::INVALID_START,
                "invalid start: no lattice connection (no collision-free straight move from the "
                "start to a lattice cell around it; try lattice=heading or a finer resolution)");
  };
  if (seeds.empty()) return noConnection();

  // Goal links: the 3 x 3 cells around each goal sample from which the goal is reached by
  // turning towards it, driving straight and turning to its yaw (a zero-length link: only the
  // final turn, checked at goal-test time). With a plain validity checker a link's motions are
  // checked lazily, when the search pops its cell (most links are never reached: eager checks
  // of all nine were a third of a solve's si->checkMotion calls on OMPL's circles harness).
  const bool lazyLinks = !v.fast();
  m.links.reserve(9 * m.goals.size());
  auto linkMotions = [&](const LatticeConnection& c, const Pose2& g) {
    const Pose2 at(g.x, g.y, m.se2 ? c.yaw : 0.0);
    return v.motion(centre(c.cell.x, c.cell.y, c.yaw), at) && (!m.se2 || v.motion(at, g));
  };
  for (std::size_t gi = 0; gi < m.goals.size(); ++gi) {
    const Pose2& g = m.goals[gi];
    for (const LatticeConnection& c :
         conn.connections(g, LatticeConnections::Side::Goal, false, 0.0, m.se2)) {
      const bool zero = c.distance < 1e-9 * res;
      if (!zero && !lazyLinks && !linkMotions(c, g)) continue;
      m.links.push_back({c.cell, static_cast<int>(gi), c.yaw, zero || !lazyLinks ? 1 : 0});
    }
  }

  // ---- validity hooks --------------------------------------------------------------------
  // The source of a cell: of its entries (one per start) the nearest, i.e. the one whose cost
  // seeded the search.
  auto sourceOf = [&](int x, int y) -> Impl::Source* {
    Impl::Source* best = nullptr;
    for (auto& s : m.sources)
      if (s.cell.x == x && s.cell.y == y && (!best || s.distance < best->distance)) best = &s;
    return best;
  };
  std::size_t sourcesOk = 0;
  auto sourceValid = [&](int x, int y) -> bool {
    Impl::Source* s = sourceOf(x, y);
    if (!s || v.timedOut()) return false;
    if (s->known == 0) s->known = sourceMotions(*s) ? 1 : -1;
    if (s->known > 0) ++sourcesOk;
    return s->known > 0;
  };
  // Turning in place at (x, y) from the entry heading (dirIn; -1: a start connection's) to the
  // direction dirOut (-1: to yawOut, a goal link's).
  auto turnOk = [&](int x, int y, int dirIn, int dirOut, double yawOut) -> bool {
    if (!m.se2) return true;
    if (dirIn >= 0 && dirOut >= 0) return v.cellTurn(x, y, dirIn, dirOut);
    double yawIn = griddir::heading(dirIn >= 0 ? dirIn : 0);
    if (dirIn < 0) {
      const Impl::Source* s = sourceOf(x, y);
      if (!s) return false;
      yawIn = s->entryYaw;
    }
    return v.cellTurnYaw(x, y, yawIn, yawOut);
  };
  auto hook = [&](int x, int y, int dirIn, int dirOut, double base) -> double {
    if (v.timedOut()) return kInf;
    if (!turnOk(x, y, dirIn, dirOut, griddir::heading(dirOut))) return kInf;
    if (!v.cellMove(x, y, dirOut)) return kInf;
    return base;
  };
  // Any-angle (Lazy Theta*) hooks: a cell entered from its parent cell (px, py) (== itself at a
  // source: the start connection's yaw) turns in place to the next segment's heading.
  auto entryYaw = [&](int px, int py, int x, int y, double& yaw) -> bool {
    if (px != x || py != y) {
      yaw = LatticeValidity::segmentYaw(px, py, x, y);
      return true;
    }
    const Impl::Source* s = sourceOf(x, y);
    if (!s) return false;
    yaw = s->entryYaw;
    return true;
  };
  auto turnYawOk = [&](int x, int y, double yawIn, double yawOut) -> bool {
    if (!m.se2) return true;
    const int dIn = latticeDirOfYaw(yawIn), dOut = latticeDirOfYaw(yawOut);
    if (dIn >= 0 && dOut >= 0) return v.cellTurn(x, y, dIn, dOut);  // tables, cached
    return v.cellTurnYaw(x, y, yawIn, yawOut);
  };
  auto lineOfSight = [&](int px, int py, int x0, int y0, int x1, int y1) -> bool {
    if (v.timedOut()) return false;
    double yawIn;
    if (!entryYaw(px, py, x0, y0, yawIn)) return false;
    if (!turnYawOk(x0, y0, yawIn, LatticeValidity::segmentYaw(x0, y0, x1, y1))) return false;
    return v.cellSegment(x0, y0, x1, y1);
  };
  auto bitmapLineOfSight = [&](int, int, int x0, int y0, int x1, int y1) -> bool {
    return !v.timedOut() && BitmapLineOfSight{&search}.los(0, 0, x0, y0, x1, y1);
  };
  // A shortcut's cost: its length, or with the clearance cost (fine lattice only) the extra cost
  // integrated along it (ClearanceCost::segmentCost, >= the length: the heuristic stays
  // admissible).
  const ClearanceCost* clearance =
      &lat == &m.lattice && m.clearance.active() ? &m.clearance : nullptr;
  // A neighbour step costs what the 8-connected lattice charges (length x (1 + mean of both
  // ends)): ClearanceCost::segmentCost samples between centres, so a diagonal step beside a
  // forbidden cell would be forbidden although the lattice allows it.
  const int latW = lat.width;
  auto segmentCost = [clearance, latW](int x0, int y0, int x1, int y1) {
    const double len = std::hypot(double(x1 - x0), double(y1 - y0));
    if (!clearance) return len;
    if (std::abs(x1 - x0) <= 1 && std::abs(y1 - y0) <= 1) {
      const float* layer = clearance->layer();
      const double a = layer[std::size_t(y0) * latW + x0], b = layer[std::size_t(y1) * latW + x1];
      return len * (1.0 + 0.5 * (a + b));  // +inf when either end is forbidden
    }
    return clearance->segmentCost(x0, y0, x1, y1);
  };
  // A GoalState / GoalStates region is satisfied only within threshold / w of one of its
  // states (w: the x-y weight of the space's distance; on SE2 and 2-D RealVector distanceGoal
  // >= w x the x-y distance): farther cells skip the virtual isSatisfied call.
  std::vector<Pose2> goalPoints;
  double nearSq = -1.0;  // < 0: no filter
  {
    const ob::Goal& goal = *pdef_->getGoal();
    double w = 1.0;
    if (m.se2) w = space.as<ob::CompoundStateSpace>()->getSubspaceWeight(0);
    if (typeid(goal) == typeid(ob::GoalState)) {
      goalPoints.push_back(stateToPose(space, goal.as<ob::GoalState>()->getState()));
    } else if (typeid(goal) == typeid(ob::GoalStates)) {
      const auto* gs = goal.as<ob::GoalStates>();
      for (std::size_t i = 0; i < gs->getStateCount(); ++i)
        goalPoints.push_back(stateToPose(space, gs->getState(static_cast<unsigned>(i))));
    }
    if (!goalPoints.empty() && w > 0.0) {
      const double r = std::max(0.0, region->getThreshold()) / w * (1.0 + 1e-9) + 1e-9 * res;
      nearSq = r * r;
    }
  }
  auto mayBeInRegion = [&](int x, int y) {
    if (nearSq < 0.0) return true;
    const Eigen::Vector2d c = lat.centre(x, y);
    for (const Pose2& g : goalPoints) {
      const double dx = c.x() - g.x, dy = c.y() - g.y;
      if (dx * dx + dy * dy <= nearSq) return true;
    }
    return false;
  };
  auto isGoalAnyAngle = [&](int px, int py, int x, int y) -> bool {
    if (v.timedOut()) return false;
    double yawIn;
    if (!entryYaw(px, py, x, y, yawIn)) return false;
    for (const auto& l : m.links) {
      if (l.cell.x != x || l.cell.y != y) continue;
      const Eigen::Vector2d c = lat.centre(x, y);
      const Pose2& g = m.goals[l.goal];
      const bool zero = std::hypot(g.x - c.x(), g.y - c.y()) < 1e-9 * res;
      if (turnYawOk(x, y, yawIn, zero ? g.yaw : l.yaw)) {
        m.reachedLink = l;
        return true;
      }
    }
    if (!mayBeInRegion(x, y)) return false;
    poseToState(space, centre(x, y, yawIn), scratch(1));
    return region->isSatisfied(scratch(1));
  };
  auto isGoalCell = [&](int x, int y, int dirIn) -> bool {
    if (v.timedOut()) return false;
    for (auto& l : m.links) {
      if (l.cell.x != x || l.cell.y != y) continue;
      const Eigen::Vector2d c = lat.centre(x, y);
      const Pose2& g = m.goals[l.goal];
      const bool zero = std::hypot(g.x - c.x(), g.y - c.y()) < 1e-9 * res;
      if (l.known == 0) {  // lazy link: its drive to the goal, checked once
        LatticeConnection lc;
        lc.cell = l.cell;
        lc.yaw = l.yaw;
        l.known = linkMotions(lc, g) ? 1 : -1;
      }
      if (l.known < 0) continue;
      if (turnOk(x, y, dirIn, -1, zero ? g.yaw : l.yaw)) {
        m.reachedLink = l;
        return true;
      }
    }
    if (!mayBeInRegion(x, y)) return false;
    double yaw = 0.0;
    if (dirIn >= 0)
      yaw = griddir::heading(dirIn);
    else if (const Impl::Source* s = sourceOf(x, y))
      yaw = s->entryYaw;
    poseToState(space, centre(x, y, yaw), scratch(1));
    return region->isSatisfied(scratch(1));
  };

  // ---- search ----------------------------------------------------------------------------
  SearchParams p = searchParams(v, ptc);
  p.connectivity = connectivity_;
  // The clearance cost lives on the fine lattice (the coarse levels are the generic path's).
  if (&lat == &m.lattice) p.cellCost = m.clearance.layer();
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
  // Any-angle needs a cheap line of sight: the configuration space or the exact bitmap. With a
  // plain validity checker it would cost one si->checkMotion per expansion (anyAngleNote()).
  const bool anyAngle = anyAngle_ && connectivity_ == 8 && (v.fast() || v.cellBitmapExact());
  if (anyAngle && v.cellBitmapExact())  // point robot on its own grid: the bitmap is exact
    r = search.searchAnyAngle(seeds, target, p,
                              anyAngleHooks(segmentCost, bitmapLineOfSight, isGoalAnyAngle));
  else if (anyAngle)
    r = search.searchAnyAngle(seeds, target, p,
                              anyAngleHooks(segmentCost, lineOfSight, isGoalAnyAngle));
  // A cell keeps one entry heading: with shortcuts it is any yaw, from which a turn in place in
  // a tight spot can collide where the 8 lattice headings need none, so the any-angle search
  // may exhaust where the 8-connected one has a path. Then the 8-connected search runs (its
  // validity caches are shared) and the note says so (printed, JSON planner_choices).
  std::uint64_t anyAngleExpansions = 0;
  if (anyAngle && m.se2 && r.status == SearchStatus::NoPath && !v.timedOut()) {
    anyAngleExpansions = r.expansions;
    autoNote_ += " (no any-angle path: 8-connected used)";
    autoNoteExtended_ = true;
    OMPL_INFORM("%s: the any-angle search found no path; searching 8-connected", getName().c_str());
  }
  if (!anyAngle || anyAngleExpansions > 0) {
    if (v.cellBitmapExact())  // point robot on its own grid
      r = search.search(seeds, target, p, NoEdgeHook{}, goalTest(isGoalCell));
    else if (!v.fast())  // a plain validity checker: check a move only when the search uses it
      r = search.search(seeds, target, p, lazyEdgeHook(hook, sourceValid), goalTest(isGoalCell));
    else
      r = search.search(seeds, target, p, edgeHook(hook), goalTest(isGoalCell));
    r.expansions += anyAngleExpansions;
  }
  m.hadSearch = true;
  m.solvedLattice = &lat;
  m.solvedSearch = &search;
  expansions_ = r.expansions;
  maxOpen_ = r.maxOpenSize;
  openSize_ = 0;

  const bool timedOut = v.timedOut() || r.status == SearchStatus::Terminated;
  const bool found = r.found() && !v.timedOut();
  if (found) m.searchCost = r.cost * res;
  m.exhausted = r.status == SearchStatus::NoPath && !timedOut;
  const ob::PlannerStatus failStatus =
      timedOut ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
  if (lazy && !found && !timedOut && r.status == SearchStatus::NoPath && sourcesOk == 0) {
    return noConnection();  // every source was popped and failed its lazy check
  }
  if (!found && !timedOut && !last) {
    finer = true;  // a coarse level: try the next finer one
    return ob::PlannerStatus::ABORT;
  }
  if (!found) {
    const std::string n = std::to_string(r.expansions);
    const std::string why =
        timedOut ? "time limit reached after " + n + " expansions"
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
  if (!src)
    return fail(ob::PlannerStatus::CRASH, "internal error: path does not begin at a source");
  // The start that produced this source (the nearest one).
  const Pose2 start = src->start;
  const bool link = found && m.reachedLink && m.reachedLink->cell == cells.back();
  const Pose2* goal = link ? &m.goals[m.reachedLink->goal] : nullptr;
  // Corners: the start, the cells (a parent chain: one straight segment each), the goal.
  const std::size_t nc = cells.size();
  std::vector<Eigen::Vector2d> K;
  K.reserve(nc + 2);
  K.push_back(start.position());
  for (const GridCell& c : cells) K.push_back(lat.centre(c.x, c.y));
  if (goal) K.push_back(goal->position());
  auto heading = [&](std::size_t i) {  // segment K[i] -> K[i + 1] as searched
    if (i == 0) return src->entryYaw;
    if (i == nc) return m.reachedLink->yaw;  // the goal link
    return LatticeValidity::segmentYaw(cells[i - 1].x, cells[i - 1].y, cells[i].x, cells[i].y);
  };
  // Shortest paths only (with the clearance cost a shortcut to the start or goal is not priced),
  // and only on an any-angle path (the 8-connected one is a chain of unit moves).
  std::size_t ka = 1, kb = K.size() - 2;
  if (found && anyAngle && anyAngleExpansions == 0 && !clearance)
    pullEndsTaut(
        K, start.yaw, goal ? &goal->yaw : nullptr, m.se2, heading,
        [&v](const Pose2& p, const Pose2& q) { return v.motion(p, q); }, ka, kb);
  std::vector<Pose2> poses;
  poses.reserve(2 * K.size() + 2);  // a corner and a turn per corner, the split half turns aside
  auto push = [&](const Pose2& q) { appendLatticePose(poses, q, m.se2); };
  auto at = [&](std::size_t i, double yaw) { return Pose2(K[i].x(), K[i].y(), m.se2 ? yaw : 0.0); };
  // Segment K[i] -> K[j] (j = i + 1 unless an end was pulled taut).
  auto segment = [&](std::size_t i, std::size_t j) {
    const bool pulled = j != i + 1;
    const double yaw = pulled ? std::atan2(K[j].y() - K[i].y(), K[j].x() - K[i].x()) : heading(i);
    push(at(i, yaw));
    if (!pulled && i >= 1 && j <= nc) {
      // An any-angle segment along a lattice direction: its unit moves (what the generic path
      // checked; the fast path merges them again).
      const GridCell& a = cells[i - 1];
      const GridCell& b = cells[j - 1];
      int steps = 0;
      const int d = LatticeValidity::latticeDirection(b.x - a.x, b.y - a.y, steps);
      for (int k = 1; d >= 0 && k < steps; ++k)
        push(centre(a.x + k * griddir::kDx[d], a.y + k * griddir::kDy[d], yaw));
    }
    push(at(j, yaw));
  };
  push(start);
  if (kb == 0) {
    segment(0, K.size() - 1);  // start to goal
  } else {
    segment(0, ka);
    for (std::size_t i = ka; i < (goal ? kb : K.size() - 1); ++i) segment(i, i + 1);
    if (goal) segment(kb, K.size() - 1);
  }
  bool exact = false;
  const double difference = r.closestDistance * res;
  if (goal) {
    push(*goal);
    exact = true;
  } else if (found) {
    exact = true;  // a lattice node inside the goal region
  }
  // Merge straight runs (same heading, no turn): the union of the cell moves.
  m.solvedResolution = res;
  if (!v.fast()) {
    // Generic path: every motion of `poses` was si->checkMotion in the search.
    return submitPath(poses, poses, exact, difference,
                      [&v](const Pose2& a, const Pose2& b) { return v.accepted(a, b); });
  }
  return submitPath(poses, mergeStraightRuns(poses, m.se2, res), exact, difference);
}

void AStar::cellPlannerData(ob::PlannerData& data) const {
  const Impl& m = *impl_;
  if (!m.solvedLattice || !m.solvedSearch) return;
  const Lattice& lat = *m.solvedLattice;
  std::vector<ob::State*> owned;
  std::unordered_map<std::size_t, unsigned> vertexOf;
  std::vector<std::pair<GridCell, GridCell>> expanded;
  m.solvedSearch->forEachExpanded([&](GridCell c, GridCell parent) {
    expanded.push_back({c, parent});
  });
  // Start vertices first.
  const std::vector<unsigned> startIdx = addStartVertices(data, m.starts, owned);
  for (const auto& [c, parent] : expanded) {
    const double yaw =
        c == parent ? 0.0 : LatticeValidity::segmentYaw(parent.x, parent.y, c.x, c.y);
    const Eigen::Vector2d p = lat.centre(c.x, c.y);
    vertexOf[lat.index(c.x, c.y)] = addVertex(data, Pose2(p.x(), p.y(), yaw), owned);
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
}

}  // namespace wmrnav
