#include "wmrnav/planning/HeadingLatticeAStar.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSqrt2 = 1.41421356237309504880;
// Equal-cost tolerance [cells]: sums of sqrt2 / sqrt5 steps in different orders differ by
// rounding only.
constexpr double kCostEps = 1e-9;

std::uint64_t quantise(double f) { return static_cast<std::uint64_t>(f * 1048576.0 + 0.5); }

enum class EntryKind : std::uint8_t { Node, Source, Goal };

struct Entry {
  std::uint64_t key;  // f quantised to 2^-20 cell
  double g;
  float turn;
  EntryKind kind;
  std::uint32_t index;  // source / link index
  std::size_t id;       // state id
};

// Heap order (std heap is a max-heap: "less" = worse): smaller f, then smaller secondary key,
// then larger g (deeper, so equal ties finish a path instead of widening). (f, secondary)
// never decreases along a path with a consistent heuristic, so popping in this order closes
// every state with the least secondary key among its cost-optimal paths; with g before the
// secondary key it would not (equal-length paths would keep arbitrary turns and reversals).
struct Worse {
  bool operator()(const Entry& a, const Entry& b) const {
    if (a.key != b.key) return a.key > b.key;
    if (a.turn != b.turn) return a.turn > b.turn;
    return a.g < b.g;
  }
};

bool better(double g, float turn, double og, float oturn) {
  return g < og - kCostEps || (g <= og + kCostEps && turn < oturn - 1e-6f);
}

}  // namespace

const char* toString(HeadingSearchStatus s) {
  switch (s) {
    case HeadingSearchStatus::Found:
      return "found";
    case HeadingSearchStatus::NoPath:
      return "no path";
    case HeadingSearchStatus::ExpansionLimit:
      return "expansion limit";
    case HeadingSearchStatus::Terminated:
      return "terminated";
    case HeadingSearchStatus::NoSource:
      return "no valid source";
  }
  return "?";
}

double HeadingLatticeAStar::norm(GridHeuristic h, int headings, double dx, double dy) {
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

void HeadingLatticeAStar::setSize(int width, int height, int headings) {
  if (width <= 0 || height <= 0)
    throw InvalidArgument("HeadingLatticeAStar: lattice size must be positive");
  const HeadingSet set(headings);
  // State ids fit in size_t; source/parent codes use 31 bits, node ids are only bounded by
  // memory, but keep them below 2^40 so the chunk table stays small.
  const std::uint64_t states = std::uint64_t(width) * std::uint64_t(height) * headings;
  if (states >= (std::uint64_t(1) << 40))
    throw InvalidArgument("HeadingLatticeAStar: lattice too large");
  if (width == width_ && height == height_ && headings == set_.size()) return;
  width_ = width;
  height_ = height;
  set_ = set;
  chunks_.clear();
  chunks_.resize((states >> kChunkBits) + 1);
  open_ = 0;
}

HeadingLatticeAStar::Node& HeadingLatticeAStar::node(std::size_t id) {
  auto& c = chunks_[id >> kChunkBits];
  if (!c) {
    c.reset(new Node[std::size_t(1) << kChunkBits]);
    for (std::size_t i = 0; i < (std::size_t(1) << kChunkBits); ++i)
      c[i] = Node{kInf, 0u, 0u, 0.0f};
  }
  return c[id & ((std::size_t(1) << kChunkBits) - 1)];
}

const HeadingLatticeAStar::Node* HeadingLatticeAStar::findNode(std::size_t id) const {
  const auto& c = chunks_[id >> kChunkBits];
  return c ? &c[id & ((std::size_t(1) << kChunkBits) - 1)] : nullptr;
}

HeadingState HeadingLatticeAStar::stateOf(std::size_t id) const {
  const std::size_t n = static_cast<std::size_t>(set_.size());
  const std::size_t cell = id / n;
  return {static_cast<int>(cell % width_), static_cast<int>(cell / width_),
          static_cast<int>(id % n)};
}

HeadingState HeadingLatticeAStar::apply(const HeadingState& s, HeadingMove m) const {
  switch (m) {
    case HeadingMove::Forward:
      return {s.x + set_.dx(s.h), s.y + set_.dy(s.h), s.h};
    case HeadingMove::Backward:
      return {s.x - set_.dx(s.h), s.y - set_.dy(s.h), s.h};
    case HeadingMove::TurnLeft:
      return {s.x, s.y, set_.next(s.h)};
    case HeadingMove::TurnRight:
      return {s.x, s.y, set_.prev(s.h)};
  }
  return s;
}

HeadingState HeadingLatticeAStar::parentOf(const HeadingState& s, std::uint32_t move) const {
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

HeadingSearchResult HeadingLatticeAStar::search(const std::vector<HeadingSource>& sources,
                                                const std::vector<HeadingGoalLink>& links,
                                                const HeadingSearchParams& p,
                                                const HeadingSearchCallbacks& cb) {
  if (width_ <= 0) throw InvalidArgument("HeadingLatticeAStar: setSize() first");
  if (p.headings != set_.size())
    throw InvalidArgument("HeadingLatticeAStar: params.headings differs from setSize()");
  if (!(p.weight >= 1.0) || !std::isfinite(p.weight))
    throw InvalidArgument("HeadingLatticeAStar: weight must be finite and >= 1");
  if (!(p.reverseCost >= 1.0) || !std::isfinite(p.reverseCost))
    throw InvalidArgument("HeadingLatticeAStar: reverseCost must be finite and >= 1");
  if (!(p.turnCost >= 0.0) || !std::isfinite(p.turnCost))
    throw InvalidArgument("HeadingLatticeAStar: turnCost must be finite and >= 0");
  if (!(p.reverseTieBreak >= 0.0) || !std::isfinite(p.reverseTieBreak))
    throw InvalidArgument("HeadingLatticeAStar: reverseTieBreak must be finite and >= 0");
  if (!cb.moveValid) throw InvalidArgument("HeadingLatticeAStar: moveValid callback missing");

  HeadingSearchResult r;
  if (open_ >= 0xfffffff0u) {  // generation wrap: forget every record
    for (auto& c : chunks_) c.reset();
    open_ = 0;
  }
  open_ += 2;
  const std::uint32_t open = open_, closed = open_ + 1;
  const int nh = set_.size();

  // Heuristic: max(0, N(centre - goal) - offset) (header comment).
  const GridHeuristic hk = p.hasGoalPoint ? p.heuristic : GridHeuristic::Zero;
  double offset = 0.0;
  if (hk != GridHeuristic::Zero) {
    const double ratio = hk == GridHeuristic::Euclidean   ? 1.0
                         : hk == GridHeuristic::Manhattan ? kSqrt2
                                                          : 1.0824;  // octile: sqrt(4 - 2 sqrt2)
    offset = std::max(0.0, p.goalRadius) * ratio * (1.0 + 1e-9);
    for (const HeadingGoalLink& l : links)
      offset = std::max(offset, norm(hk, nh, l.x - p.goalX, l.y - p.goalY) - l.cost);
    offset += 1e-9;
  }
  auto dist = [&](int x, int y) { return norm(hk, nh, x - p.goalX, y - p.goalY); };
  auto heur = [&](int x, int y) {
    const double v = dist(x, y) - offset;
    return v > 0.0 ? v * p.weight : 0.0;
  };

  std::unordered_map<std::size_t, std::vector<std::uint32_t>> linksAt;
  int lx0 = width_, ly0 = height_, lx1 = -1, ly1 = -1;  // their bounding box: skips the lookup
  for (std::size_t k = 0; k < links.size(); ++k)
    if (inside(links[k].x, links[k].y)) {
      linksAt[std::size_t(links[k].y) * width_ + links[k].x].push_back(std::uint32_t(k));
      lx0 = std::min(lx0, links[k].x);
      ly0 = std::min(ly0, links[k].y);
      lx1 = std::max(lx1, links[k].x);
      ly1 = std::max(ly1, links[k].y);
    }

  std::vector<Entry> heap;
  heap.reserve(1024);
  auto push = [&](const Entry& e) {
    heap.push_back(e);
    std::push_heap(heap.begin(), heap.end(), Worse{});
  };
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const HeadingSource& s = sources[i];
    if (!inside(s.state.x, s.state.y) || s.state.h < 0 || s.state.h >= nh) continue;
    const double g = s.g;
    push({quantise(g + heur(s.state.x, s.state.y)), g, float(s.turn), EntryKind::Source,
          std::uint32_t(i), index(s.state)});
  }
  if (heap.empty()) {
    r.status = HeadingSearchStatus::NoSource;
    return r;
  }

  const std::uint32_t interval = p.checkInterval ? p.checkInterval : 128;
  std::uint32_t countdown = interval;
  std::uint64_t expansions = 0;
  std::size_t maxOpen = heap.size();
  std::size_t bestId = 0;
  bool haveBest = false;
  double bestH = kInf, bestG = 0.0;
  bool found = false;
  std::size_t endId = 0;
  const bool reverse = p.reverse;
  // Closeness for approximate solutions: Euclidean, whatever the heuristic.
  auto closeness = [&](int x, int y) {
    return p.hasGoalPoint ? std::hypot(x - p.goalX, y - p.goalY) : 0.0;
  };

  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), Worse{});
    const Entry e = heap.back();
    heap.pop_back();
    const HeadingState s = stateOf(e.id);
    if (e.kind == EntryKind::Goal) {
      if (!cb.linkValid || cb.linkValid(s, e.index)) {
        found = true;
        endId = e.id;
        r.link = static_cast<int>(e.index);
        r.cost = e.g;
        break;
      }
      continue;
    }
    Node& n = node(e.id);
    if (n.stamp == closed) continue;
    if (e.kind == EntryKind::Source) {
      if (n.stamp == open && !better(e.g, e.turn, n.g, n.turn)) continue;
      if (cb.sourceValid && !cb.sourceValid(e.index)) continue;
      ++r.sourcesAccepted;
      n = Node{e.g, open, kFromSource | e.index, e.turn};
    } else if (n.stamp != open || e.g != n.g || e.turn != n.turn) {
      continue;  // stale duplicate: a better entry for this state was pushed later
    }
    n.stamp = closed;
    ++expansions;
    const double g = n.g;
    const float turn = n.turn;
    {
      const double hc = closeness(s.x, s.y);
      if (!haveBest || hc < bestH || (hc == bestH && g < bestG)) {
        haveBest = true;
        bestH = hc;
        bestG = g;
        bestId = e.id;
      }
    }
    if (cb.isGoal && cb.isGoal(s)) {
      found = true;
      endId = e.id;
      r.cost = g;
      break;
    }
    if (p.maxExpansions && expansions >= p.maxExpansions) {
      r.status = HeadingSearchStatus::ExpansionLimit;
      break;
    }
    if (--countdown == 0) {
      countdown = interval;
      if (p.progress) p.progress(expansions, heap.size());
      if (p.terminate && p.terminate()) {
        r.status = HeadingSearchStatus::Terminated;
        break;
      }
    }
    // Goal links from this cell: entries of the virtual goal node, checked when popped.
    if (s.x >= lx0 && s.x <= lx1 && s.y >= ly0 && s.y <= ly1) {
      auto it = linksAt.find(std::size_t(s.y) * width_ + s.x);
      if (it != linksAt.end())
        for (std::uint32_t k : it->second) {
          const HeadingGoalLink& l = links[k];
          const double a = std::abs(angleDiff(l.yaw, set_.yaw(s.h)));
          const double ng = g + l.cost + p.turnCost * a;
          push({quantise(ng), ng, turn + float(a + l.turn), EntryKind::Goal, k, e.id});
        }
    }
    for (int mv = 0; mv < 4; ++mv) {
      const HeadingMove m = static_cast<HeadingMove>(mv);
      if (m == HeadingMove::Backward && !reverse) continue;
      const HeadingState t = apply(s, m);
      if (!inside(t.x, t.y)) continue;
      const std::size_t tid = index(t);
      Node& tn = node(tid);
      if (tn.stamp == closed) continue;
      double cost;
      float dturn = 0.0f;
      if (m == HeadingMove::Forward) {
        cost = set_.length(s.h);
      } else if (m == HeadingMove::Backward) {
        cost = set_.length(s.h) * p.reverseCost;
        dturn = float(set_.length(s.h) * p.reverseTieBreak);
      } else {
        const double a = m == HeadingMove::TurnLeft ? set_.turnAngle(s.h) : set_.turnAngle(t.h);
        cost = p.turnCost * a;
        dturn = float(a);
      }
      const double ng = g + cost;
      const float nt = turn + dturn;
      if (tn.stamp == open && !better(ng, nt, tn.g, tn.turn)) continue;
      if (!cb.moveValid(s, m)) continue;
      tn = Node{ng, open, std::uint32_t(mv), nt};
      push({quantise(ng + heur(t.x, t.y)), ng, nt, EntryKind::Node, 0u, tid});
    }
    if (heap.size() > maxOpen) maxOpen = heap.size();
  }
  r.expansions = expansions;
  r.maxOpenSize = maxOpen;
  if (found) {
    r.status = HeadingSearchStatus::Found;
  } else if (r.status != HeadingSearchStatus::ExpansionLimit &&
             r.status != HeadingSearchStatus::Terminated) {
    r.status = r.sourcesAccepted == 0 ? HeadingSearchStatus::NoSource : HeadingSearchStatus::NoPath;
  }
  if (!found) {
    if (!haveBest) return r;
    endId = bestId;
    r.cost = bestG;
  }
  const HeadingState end = stateOf(endId);
  r.closestDistance = closeness(end.x, end.y);
  // Parents back to a source.
  HeadingState cur = end;
  for (;;) {
    r.path.push_back(cur);
    const Node* nd = findNode(index(cur));
    if (!nd || (nd->parent & kFromSource)) {
      r.source = nd ? static_cast<int>(nd->parent & ~kFromSource) : -1;
      break;
    }
    cur = parentOf(cur, nd->parent);
  }
  std::reverse(r.path.begin(), r.path.end());
  return r;
}

void HeadingLatticeAStar::forEachExpanded(
    const std::function<void(const HeadingState&, const HeadingState&, int)>& f) const {
  const std::uint32_t closed = open_ + 1;
  if (open_ == 0) return;
  for (std::size_t c = 0; c < chunks_.size(); ++c) {
    if (!chunks_[c]) continue;
    for (std::size_t i = 0; i < (std::size_t(1) << kChunkBits); ++i) {
      const Node& n = chunks_[c][i];
      if (n.stamp != closed) continue;
      const std::size_t id = (c << kChunkBits) | i;
      if (id >= stateCount()) break;
      const HeadingState s = stateOf(id);
      if (n.parent & kFromSource)
        f(s, s, static_cast<int>(n.parent & ~kFromSource));
      else
        f(s, parentOf(s, n.parent), -1);
    }
  }
}

}  // namespace wmrnav
