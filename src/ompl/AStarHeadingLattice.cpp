// wmrnav::AStar on the heading lattice: A* over (cell, heading) states (HeadingLatticeSearch)
// with lazily checked start / goal connections (AStar.h). Validity: LatticeValidity.
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>

#include <cmath>
#include <tuple>
#include <unordered_map>

#include "AStarImpl.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/ompl/LatticeConnections.h"
#include "wmrnav/ompl/StateConversion.h"

namespace ob = ompl::base;

namespace wmrnav {

ob::PlannerStatus AStar::solveHeading(const ob::PlannerTerminationCondition& ptc,
                                      const ob::GoalRegion* region) {
  Impl& m = *impl_;
  const ob::StateSpace& space = *si_->getStateSpace();
  const Lattice& lat = m.lattice;
  const double res = lat.resolution;
  LatticeValidity& v = *m.validity;
  m.hsearch.setSize(lat.width, lat.height, headings_);
  v.setHeadingSearch(&m.hsearch);
  const HeadingSet& hs = m.hsearch.headings();
  m.lastHeading = true;
  m.drives.clear();
  m.hsources.clear();
  m.hlinks.clear();
  m.hlinkSpecs.clear();
  lastBackward_ = 0;

  auto statePose = [&](const HeadingState& s) {
    const Eigen::Vector2d c = lat.centre(s.x, s.y);
    return Pose2(c.x(), c.y(), hs.yaw(s.h));
  };
  const double tc = turnCost_ / res;  // cell units per rad
  const double rc = reverseCost_;
  // Tie-break (secondary key only): 1 m of backward travel weighs like 0.1 rad of turning.
  const double reverseTie = 0.1 * res;  // rad per cell

  // ---- lattice moves ---------------------------------------------------------------------
  HeadingSearchCallbacks cb;
  cb.moveValid = [&](const HeadingState& s, HeadingMove mv) -> bool {
    if (v.timedOut()) return false;
    switch (mv) {
      case HeadingMove::Forward:
        return v.headingForward(s);
      case HeadingMove::Backward:
        return v.headingForward(m.hsearch.apply(s, HeadingMove::Backward));
      case HeadingMove::TurnLeft:
        return v.headingTurn(s);
      case HeadingMove::TurnRight:
        return v.headingTurn(HeadingState{s.x, s.y, hs.prev(s.h)});
    }
    return false;
  };
  // A connection's drive a -> b -> c, checked once.
  auto driveOk = [&](Impl::Drive& d) {
    if (d.known == 0) {
      bool ok = true;
      for (const auto& [p, q] : {std::make_pair(d.a, d.b), std::make_pair(d.b, d.c)}) {
        if (!ok) break;
        if (std::abs(p.x - q.x) < 1e-12 && std::abs(p.y - q.y) < 1e-12 &&
            std::abs(angleDiff(p.yaw, q.yaw)) < 1e-12)
          continue;
        ok = v.expensiveMotion(p, q);
      }
      d.known = ok ? 1 : -1;
    }
    return d.known > 0;
  };

  // ---- start and goal connections --------------------------------------------------------
  // The cells around the pose and along its heading line, forward and (reverse) backward.
  const LatticeConnections conn(lat, [&](int x, int y) { return v.headingCellUsable(x, y); });
  std::vector<HeadingSource> sources;
  for (std::size_t si = 0; si < m.starts.size(); ++si) {
    const Pose2& s = m.starts[si];
    for (const LatticeConnection& c :
         conn.connections(s, LatticeConnections::Side::Start, reverse_, kLineReach)) {
      const Eigen::Vector2d cc = lat.centre(c.cell.x, c.cell.y);
      const int drive = static_cast<int>(m.drives.size());
      m.drives.push_back({s, Pose2(s.x, s.y, c.yaw), Pose2(cc.x(), cc.y(), c.yaw), 0});
      int lo, hi;
      hs.bracket(c.yaw, lo, hi);
      const std::vector<int> hsList = lo == hi ? std::vector<int>{lo} : std::vector<int>{lo, hi};
      for (int h : hsList) {
        const double turn =
            std::abs(angleDiff(c.yaw, s.yaw)) + std::abs(angleDiff(hs.yaw(h), c.yaw));
        sources.push_back({{c.cell.x, c.cell.y, h},
                           c.distance / res * (c.backward ? rc : 1.0) + tc * turn,
                           turn + (c.backward ? c.distance / res * reverseTie : 0.0)});
        m.hsources.push_back({static_cast<int>(si), drive, {c.cell.x, c.cell.y, h}});
      }
    }
  }
  for (std::size_t gi = 0; gi < m.goals.size(); ++gi) {
    const Pose2& g = m.goals[gi];
    for (const LatticeConnection& c :
         conn.connections(g, LatticeConnections::Side::Goal, reverse_, kLineReach)) {
      const Eigen::Vector2d cc = lat.centre(c.cell.x, c.cell.y);
      const int drive = static_cast<int>(m.drives.size());
      m.drives.push_back({Pose2(cc.x(), cc.y(), c.yaw), Pose2(g.x, g.y, c.yaw), g, 0});
      const double turn = std::abs(angleDiff(g.yaw, c.yaw));
      m.hlinkSpecs.push_back({c.cell.x, c.cell.y, c.yaw,
                              c.distance / res * (c.backward ? rc : 1.0) + tc * turn,
                              turn + (c.backward ? c.distance / res * reverseTie : 0.0)});
      m.hlinks.push_back({static_cast<int>(gi), drive});
    }
  }
  cb.sourceValid = [&](std::size_t i) -> bool {
    if (v.timedOut()) return false;
    const Impl::HSource& src = m.hsources[i];
    Impl::Drive& d = m.drives[src.drive];
    if (!driveOk(d)) return false;
    return v.headingTurnYaw(src.state.x, src.state.y, d.c.yaw, hs.yaw(src.state.h));
  };
  cb.linkValid = [&](const HeadingState& s, std::size_t k) -> bool {
    if (v.timedOut()) return false;
    Impl::Drive& d = m.drives[m.hlinks[k].drive];
    // The drive first: it is shared by the link's headings and cached.
    return driveOk(d) && v.headingTurnYaw(s.x, s.y, hs.yaw(s.h), d.a.yaw);
  };
  cb.isGoal = [&](const HeadingState& s) -> bool {
    if (v.timedOut()) return false;
    poseToState(space, statePose(s), scratch(1));
    return region->isSatisfied(scratch(1));
  };

  // ---- search ----------------------------------------------------------------------------
  SearchParams p = searchParams(v, ptc);
  p.headings = headings_;
  p.reverse = reverse_;
  p.reverseCost = reverseCost_;
  p.turnCost = tc;
  p.reverseTieBreak = reverseTie;
  p.cellCost = m.clearance.layer();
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

  const bool found = r.found() && !v.timedOut();
  if (found) m.searchCost = r.cost * res;
  const bool timeout = v.timedOut() || r.status == SearchStatus::Terminated;
  m.exhausted = r.status == SearchStatus::NoPath && !timeout;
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
  appendLatticePose(poses, sd.a, true);
  appendLatticePose(poses, sd.b, true);
  appendLatticePose(poses, sd.c, true);
  for (const HeadingState& s : r.path) appendLatticePose(poses, statePose(s), true);
  bool exact = false;
  if (found && r.link >= 0) {
    const Impl::Drive& gd = m.drives[m.hlinks[static_cast<std::size_t>(r.link)].drive];
    appendLatticePose(poses, gd.a, true);
    appendLatticePose(poses, gd.b, true);
    appendLatticePose(poses, gd.c, true);
    exact = true;
  } else if (found) {
    exact = true;  // a lattice state inside the goal region
  }
  return submitPath(poses, mergeStraightRuns(poses, true, res), exact, r.closestDistance * res);
}

void AStar::headingPlannerData(ob::PlannerData& data) const {
  // Vertices: the starts, then every expanded (cell, heading) state; edges: parent -> state,
  // and start -> state for states entered through a start connection.
  const Impl& m = *impl_;
  const Lattice& lat = m.lattice;
  const HeadingSet& hs = m.hsearch.headings();
  std::vector<ob::State*> owned;
  const std::vector<unsigned> startIdx = addStartVertices(data, m.starts, owned);
  std::unordered_map<std::size_t, unsigned> vertexOf;
  std::vector<std::tuple<HeadingState, HeadingState, int>> expanded;
  m.hsearch.forEachExpanded([&](const HeadingState& s, const HeadingState& parent, int src) {
    expanded.emplace_back(s, parent, src);
  });
  for (const auto& [s, parent, src] : expanded) {
    const Eigen::Vector2d c = lat.centre(s.x, s.y);
    vertexOf[m.hsearch.index(s)] = addVertex(data, Pose2(c.x(), c.y(), hs.yaw(s.h)), owned);
  }
  for (const auto& [s, parent, src] : expanded) {
    const unsigned vtx = vertexOf.at(m.hsearch.index(s));
    if (src >= 0) {
      const std::size_t i = static_cast<std::size_t>(src);
      data.addEdge(startIdx[i < m.hsources.size() ? m.hsources[i].start : 0], vtx);
    } else {
      auto it = vertexOf.find(m.hsearch.index(parent));
      if (it != vertexOf.end()) data.addEdge(it->second, vtx);
    }
  }
  data.decoupleFromPlanner();
  for (ob::State* s : owned) si_->freeState(s);
}

}  // namespace wmrnav
