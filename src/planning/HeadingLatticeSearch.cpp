#include "wmrnav/planning/HeadingLatticeSearch.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/planning/CostToGoHeuristic.h"

namespace wmrnav {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
// [cells] The cost-to-go of states that cannot reach the goal even in the 2-D relaxation.
constexpr double kUnreachable = 1e8;

}  // namespace

double HeadingLatticeSearch::norm(GridHeuristic h, int headings, double dx, double dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  switch (h) {
    case GridHeuristic::Octile: {
      // The gauge of the convex hull of the moves (each scaled to unit length): a norm, exact
      // for every move and for any mix of the two moves around a direction. By symmetry only the
      // first octant's moves are needed.
      static const std::vector<std::pair<int, int>> oct8 = {{1, 0}, {1, 1}};
      static const std::vector<std::pair<int, int>> oct16 = {{1, 0}, {2, 1}, {1, 1}};
      static const std::vector<std::pair<int, int>> oct32 = {
          {1, 0}, {4, 1}, {2, 1}, {4, 3}, {1, 1}};
      const auto& oct = headings == 8 ? oct8 : headings == 16 ? oct16 : oct32;
      const double vx = std::max(dx, dy), vy = std::min(dx, dy);
      for (std::size_t k = 0; k + 1 < oct.size(); ++k) {
        const double ax = oct[k].first, ay = oct[k].second;
        const double bx = oct[k + 1].first, by = oct[k + 1].second;
        if (k + 2 < oct.size() && bx * vy - by * vx > 0.0) continue;  // v beyond b
        const double det = ax * by - ay * bx;
        const double alpha = (vx * by - vy * bx) / det, beta = (ax * vy - ay * vx) / det;
        return alpha * std::hypot(ax, ay) + beta * std::hypot(bx, by);
      }
      return 0.0;
    }
    case GridHeuristic::Euclidean:
      return std::sqrt(dx * dx + dy * dy);
    case GridHeuristic::Manhattan:
      return dx + dy;
    case GridHeuristic::Zero:
      return 0.0;
  }
  return 0.0;
}

const HeadingSet& HeadingLatticeSearch::sharedSet(int n) {
  static const HeadingSet s8(8), s16(16), s32(32);
  if (n == 8) return s8;
  if (n == 16) return s16;
  if (n == 32) return s32;
  throw InvalidArgument("HeadingSet: headings must be 8, 16 or 32, got " + std::to_string(n));
}

void HeadingLatticeSearch::setSize(int width, int height, int headings) {
  if (width <= 0 || height <= 0)
    throw InvalidArgument("HeadingLatticeSearch: lattice size must be positive");
  const HeadingSet* set = &sharedSet(headings);
  // State ids fit in size_t; source/parent codes use 31 bits, node ids are only bounded by
  // memory, but keep them below 2^40 so the chunk table stays small.
  const std::uint64_t states = std::uint64_t(width) * std::uint64_t(height) * headings;
  if (states >= (std::uint64_t(1) << 40))
    throw InvalidArgument("HeadingLatticeSearch: lattice too large");
  width_ = width;
  height_ = height;
  set_ = set;
  ws_.reserve(states + kMaxVirtual);  // keeps the records when the size is unchanged
}

HeadingState HeadingLatticeSearch::stateOf(std::size_t id) const {
  const std::size_t n = static_cast<std::size_t>(set_->size());
  const std::size_t cell = id / n;
  return {static_cast<int>(cell % width_), static_cast<int>(cell / width_),
          static_cast<int>(id % n)};
}

HeadingState HeadingLatticeSearch::apply(const HeadingState& s, HeadingMove m) const {
  switch (m) {
    case HeadingMove::Forward:
      return {s.x + set_->dx(s.h), s.y + set_->dy(s.h), s.h};
    case HeadingMove::Backward:
      return {s.x - set_->dx(s.h), s.y - set_->dy(s.h), s.h};
    case HeadingMove::TurnLeft:
      return {s.x, s.y, set_->next(s.h)};
    case HeadingMove::TurnRight:
      return {s.x, s.y, set_->prev(s.h)};
  }
  return s;
}

HeadingState HeadingLatticeSearch::parentOf(const HeadingState& s, std::uint32_t move) const {
  switch (static_cast<HeadingMove>(move)) {
    case HeadingMove::Forward:
      return apply(s, HeadingMove::Backward);
    case HeadingMove::Backward:
      return apply(s, HeadingMove::Forward);
    case HeadingMove::TurnLeft:
      return apply(s, HeadingMove::TurnRight);
    case HeadingMove::TurnRight:
      return apply(s, HeadingMove::TurnLeft);
  }
  return s;
}

// The heading lattice as a domain of the engine (ids: header comment).
struct HeadingLatticeSearch::Domain {
  HeadingLatticeSearch& L;
  const std::vector<HeadingSource>& sources;
  const std::vector<HeadingGoalLink>& links;
  const SearchParams& p;
  const HeadingSearchCallbacks& cb;
  std::size_t N, linkBase;
  int nh;
  GridHeuristic hk;
  double offset;
  std::size_t accepted = 0;
  int lx0, ly0, lx1, ly1;  // bounding box of the link cells: skips the lookup
  std::unordered_map<std::size_t, std::vector<std::uint32_t>> linksAt;
  // The cost layer (SearchParams::cellCost) and, with useCostToGo, the cost-to-go heuristic;
  // the per-move cost factor is CostToGoHeuristic::factor (one implementation for both).
  const float* layer = nullptr;
  CostToGoHeuristic& ctg;
  bool useCostToGo = false;

  // Goal cells of the cost-to-go: each link's cell at the link's cost (the turn onto it is >= 0)
  // and, for a goal region, every cell within goalRadius of the goal point at 0.
  void prepareCostToGo() {
    ctg.begin(L.width_, L.height_, *L.set_, layer, p.reverse, p.reverseCost);
    if (!useCostToGo) return;
    for (const HeadingGoalLink& l : links) ctg.addSeed(l.x, l.y, l.cost);
    const double r = std::max(0.0, p.goalRadius) * (1.0 + 1e-9) + 1e-9;
    const int x0 = static_cast<int>(std::floor(p.goalX - r)),
              x1 = static_cast<int>(std::ceil(p.goalX + r));
    const int y0 = static_cast<int>(std::floor(p.goalY - r)),
              y1 = static_cast<int>(std::ceil(p.goalY + r));
    for (int y = std::max(0, y0); y <= std::min(L.height_ - 1, y1); ++y)
      for (int x = std::max(0, x0); x <= std::min(L.width_ - 1, x1); ++x)
        if (std::hypot(x - p.goalX, y - p.goalY) <= r) ctg.addSeed(x, y, 0.0);
    // Towards the start: the heuristic's queries are around the start-goal corridor.
    for (const HeadingSource& s : sources)
      if (L.inside(s.state.x, s.state.y)) {
        ctg.setFocus(s.state.x, s.state.y);
        break;
      }
    ctg.setTerminate(p.terminate);
  }
  double costFactor(int x, int y, int h) const { return ctg.factor(x, y, h); }

  std::size_t stateCount() const { return linkBase + links.size() * nh; }
  template <class Push>
  void seed(Push&& push) {
    for (std::size_t i = 0; i < sources.size(); ++i) {
      const HeadingSource& s = sources[i];
      if (!L.inside(s.state.x, s.state.y) || s.state.h < 0 || s.state.h >= nh) continue;
      push(N + i, s.g, float(s.turn), 0u);
    }
  }
  double dist(int x, int y) const { return norm(hk, nh, x - p.goalX, y - p.goalY); }
  double heuristic(std::size_t id) {
    HeadingState s;
    if (id < N)
      s = L.stateOf(id);
    else if (id < linkBase)
      s = sources[id - N].state;
    else
      return 0.0;  // a goal link: its cost already reaches the goal
    if (hk == GridHeuristic::Zero) return 0.0;
    if (useCostToGo) {
      const double c = ctg.at(s.x, s.y);
      // +inf: no goal cell reachable even in the relaxation (a finite stand-in keeps the heap's
      // quantised keys in range; such states are popped last). -1: the termination callback
      // stopped the Dijkstra; the search stops at its next poll, the norm below is admissible.
      if (c >= 0.0) return c < kUnreachable ? c : kUnreachable;
    }
    const double v = dist(s.x, s.y) - offset;
    return v > 0.0 ? v : 0.0;
  }
  bool counts(std::size_t id) const { return id < N; }
  double closeness(std::size_t id) const {
    const HeadingState s = L.stateOf(id);
    return p.hasGoalPoint ? std::hypot(s.x - p.goalX, s.y - p.goalY) : 0.0;
  }
  HeadingState linkState(std::size_t id) const {
    const std::size_t k = (id - linkBase) / nh;
    return {links[k].x, links[k].y, static_cast<int>((id - linkBase) % nh)};
  }
  bool isGoal(std::size_t id, const SearchNode&) {
    if (id < N) return cb.isGoal && cb.isGoal(L.stateOf(id));
    if (id < linkBase) return false;
    const std::size_t k = (id - linkBase) / nh;
    return !cb.linkValid || cb.linkValid(linkState(id), k);
  }
  template <class Relax>
  void expand(std::size_t id, const SearchNode& n, Relax&& relax) {
    if (id >= linkBase) return;  // a link whose check failed: a dead end
    if (id >= N) {               // a source: its lazy check, then its lattice state
      const std::size_t i = id - N;
      if (cb.sourceValid && !cb.sourceValid(i)) return;
      ++accepted;
      relax(L.index(sources[i].state), 0.0, 0.0f, kFromSource | std::uint32_t(i),
            [] { return 0.0; });
      return;
    }
    const HeadingState s = L.stateOf(id);
    const HeadingSet& hs = *L.set_;
    // Goal links from this cell: virtual nodes, checked when popped.
    if (s.x >= lx0 && s.x <= lx1 && s.y >= ly0 && s.y <= ly1) {
      auto it = linksAt.find(std::size_t(s.y) * L.width_ + s.x);
      if (it != linksAt.end())
        for (std::uint32_t k : it->second) {
          const HeadingGoalLink& l = links[k];
          const double a = std::abs(angleDiff(l.yaw, hs.yaw(s.h)));
          const double c = l.cost + p.turnCost * a;
          relax(linkBase + std::size_t(k) * nh + s.h, c, float(a + l.turn), 0u, [c] { return c; });
        }
    }
    (void)n;
    for (int mv = 0; mv < 4; ++mv) {
      const HeadingMove m = static_cast<HeadingMove>(mv);
      if (m == HeadingMove::Backward && !p.reverse) continue;
      const HeadingState t = L.apply(s, m);
      if (!L.inside(t.x, t.y)) continue;
      double cost;
      float dturn = 0.0f;
      if (m == HeadingMove::Forward) {
        cost = hs.length(s.h);
        if (layer) cost *= costFactor(s.x, s.y, s.h);
      } else if (m == HeadingMove::Backward) {
        cost = hs.length(s.h) * p.reverseCost;
        if (layer) cost *= costFactor(t.x, t.y, s.h);  // the forward move from t, reversed
        dturn = float(hs.length(s.h) * p.reverseTieBreak);
      } else {
        const double a = m == HeadingMove::TurnLeft ? hs.turnAngle(s.h) : hs.turnAngle(t.h);
        cost = p.turnCost * a;
        dturn = float(a);
      }
      if (!(cost < std::numeric_limits<double>::infinity())) continue;  // a forbidden cell
      relax(L.index(t), cost, dturn, std::uint32_t(mv), [&, cost] {
        return cb.moveValid(s, m) ? cost : std::numeric_limits<double>::infinity();
      });
    }
  }
};

HeadingSearchResult HeadingLatticeSearch::search(const std::vector<HeadingSource>& sources,
                                                 const std::vector<HeadingGoalLink>& links,
                                                 const SearchParams& p,
                                                 const HeadingSearchCallbacks& cb) {
  if (width_ <= 0) throw InvalidArgument("HeadingLatticeSearch: setSize() first");
  if (p.headings != set_->size())
    throw InvalidArgument("HeadingLatticeSearch: params.headings differs from setSize()");
  checkSearchParams(p, "HeadingLatticeSearch");
  if (!(p.reverseCost >= 1.0) || !std::isfinite(p.reverseCost))
    throw InvalidArgument("HeadingLatticeSearch: reverseCost must be finite and >= 1");
  if (!(p.turnCost >= 0.0) || !std::isfinite(p.turnCost))
    throw InvalidArgument("HeadingLatticeSearch: turnCost must be finite and >= 0");
  if (!(p.reverseTieBreak >= 0.0) || !std::isfinite(p.reverseTieBreak))
    throw InvalidArgument("HeadingLatticeSearch: reverseTieBreak must be finite and >= 0");
  if (!cb.moveValid) throw InvalidArgument("HeadingLatticeSearch: moveValid callback missing");
  const int nh = set_->size();
  if (sources.size() + links.size() * std::size_t(nh) > kMaxVirtual)
    throw InvalidArgument("HeadingLatticeSearch: " + std::to_string(sources.size()) +
                          " sources and " + std::to_string(links.size()) +
                          " goal links exceed the ceiling of 2^20 connection nodes");

  const std::size_t N = stateCount();
  Domain d{*this,
           sources,
           links,
           p,
           cb,
           N,
           N + sources.size(),
           nh,
           p.hasGoalPoint ? p.heuristic : GridHeuristic::Zero,
           0.0,
           0,
           width_,
           height_,
           -1,
           -1,
           {},
           p.cellCost,
           costToGo_,
           false};
  // Heuristic: max(0, N(centre - goal) - offset) (header comment).
  if (d.hk != GridHeuristic::Zero) {
    const double ratio = d.hk == GridHeuristic::Euclidean   ? 1.0
                         : d.hk == GridHeuristic::Manhattan ? kSqrt2
                                                            : 1.0824;  // octile: sqrt(4 - 2 sqrt2)
    d.offset = std::max(0.0, p.goalRadius) * ratio * (1.0 + 1e-9);
    for (const HeadingGoalLink& l : links)
      d.offset = std::max(d.offset, norm(d.hk, nh, l.x - p.goalX, l.y - p.goalY) - l.cost);
    d.offset += 1e-9;
  }
  for (std::size_t k = 0; k < links.size(); ++k)
    if (inside(links[k].x, links[k].y)) {
      d.linksAt[std::size_t(links[k].y) * width_ + links[k].x].push_back(std::uint32_t(k));
      d.lx0 = std::min(d.lx0, links[k].x);
      d.ly0 = std::min(d.ly0, links[k].y);
      d.lx1 = std::max(d.lx1, links[k].x);
      d.ly1 = std::max(d.ly1, links[k].y);
    }
  d.useCostToGo = p.costHeuristic && p.cellCost &&
                  (d.hk == GridHeuristic::Octile || d.hk == GridHeuristic::Euclidean);
  d.prepareCostToGo();
  SearchParams q = p;
  if (!q.checkInterval) q.checkInterval = 128;
  const SearchOutcome o = runAStar(d, ws_, q);

  HeadingSearchResult r;
  r.status = o.status;
  r.expansions = o.expansions;
  r.maxOpenSize = o.maxOpenSize;
  r.sourcesAccepted = d.accepted;
  if (!o.found && r.status == SearchStatus::NoPath && d.accepted == 0)
    r.status = SearchStatus::InvalidStart;
  std::size_t endId;
  if (o.found) {
    r.cost = ws_.find(o.end)->g;
    if (o.end >= d.linkBase) {
      r.link = static_cast<int>((o.end - d.linkBase) / nh);
      endId = index(d.linkState(o.end));
    } else {
      endId = o.end;
    }
  } else {
    if (!o.haveClosest) return r;
    endId = o.closest;
    r.cost = ws_.find(endId)->g;
  }
  const HeadingState end = stateOf(endId);
  r.closest = end;
  r.closestDistance = d.closeness(endId);
  HeadingState cur = end;
  for (;;) {
    r.path.push_back(cur);
    const SearchNode* nd = ws_.find(index(cur));
    if (!nd || (nd->parent & kFromSource)) {
      r.source = nd ? static_cast<int>(nd->parent & ~kFromSource) : -1;
      break;
    }
    cur = parentOf(cur, nd->parent);
  }
  std::reverse(r.path.begin(), r.path.end());
  return r;
}

void HeadingLatticeSearch::forEachExpanded(
    const std::function<void(const HeadingState&, const HeadingState&, int)>& f) const {
  const std::size_t N = stateCount();
  ws_.forEachClosed([&](std::size_t id, const SearchNode& n) {
    if (id >= N) return;
    const HeadingState s = stateOf(id);
    if (n.parent & kFromSource)
      f(s, s, static_cast<int>(n.parent & ~kFromSource));
    else
      f(s, parentOf(s, n.parent), -1);
  });
}

}  // namespace wmrnav
