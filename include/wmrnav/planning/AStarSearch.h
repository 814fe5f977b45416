// The one A* engine of wmrnav (no OMPL inside): best-first search over the integer state ids of a
// *domain*, with one indexed 4-ary heap (decrease-key, one entry per state), one parameter,
// status and result type, and search memory owned by a reusable SearchWorkspace.
//
// Mapping of the paper's Section 3.1 (Steps 1-13) onto AStarSearch::run:
//   Step 1    OPEN = the workspace heap, seeded by Domain::seed (g(n0) = the source cost).
//   Step 2    loop while OPEN is not empty; exhausted -> NoPath (the "fail plan").
//   Step 3    pop the least (f, secondary key, -g) state and close it; goal test on the popped
//             state (so the cost is optimal with an admissible, consistent heuristic).
//   Steps 4-7 Domain::expand offers each successor with its base cost; the engine skips closed
//             states and those the base cost cannot improve *before* the domain's (possibly
//             expensive, exact) validity/cost callback runs: edges are checked lazily.
//   Steps 8-10 push, or decrease-key in place; parent = the domain's 32-bit parent code.
//   Steps 11-13 the domain rebuilds the path from parent codes (Domain-specific).
// Closed states are never re-opened: with the consistent heuristics (octile, euclidean, zero)
// they already have optimal g; weighted A* without re-opening stays within w x optimal.
//
// The domain (cell lattice, heading lattice, ...) knows nothing of the search (warthog's split);
// it supplies ids, successors, heuristic, goal test. The engine knows nothing of geometry.
//
// Memory (BasicSearchWorkspace): node records (24 B), flat up to 2^24 ids (pages mapped by the OS
// on first touch) or in chunks of 2^14 ids allocated when first touched, kept for later queries;
// a query starts by bumping a generation stamp, never by clearing or allocating memory
// proportional to the map. Sized once per map (reserve()). Heap entries: 16 B on the cell
// lattice, 24 B with the secondary key on the heading lattice.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <type_traits>
#include <vector>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {

enum class GridHeuristic {
  Octile,     ///< the shortest distance on an empty lattice with its moves (default)
  Euclidean,  ///< sqrt(dx^2 + dy^2): admissible for every move
  Manhattan,  ///< dx + dy: exact on an empty 4-grid; NOT admissible with diagonal moves
  Zero        ///< Dijkstra
};
/// "octile", "euclidean", "manhattan", "zero" (or "dijkstra"); throws InvalidArgument.
GridHeuristic parseGridHeuristic(const std::string& name);
const char* toString(GridHeuristic h);

/// Why a search ended.
enum class SearchStatus {
  Found,           ///< path to a goal state
  NoPath,          ///< OPEN exhausted: goal unreachable from every source
  ExpansionLimit,  ///< maxExpansions reached first
  Terminated,      ///< the terminate callback returned true
  InvalidStart,    ///< no usable source (none inside / free, or every lazy source check failed)
  InvalidGoal      ///< goal state blocked or outside the lattice (single-goal search)
};
const char* toString(SearchStatus s);

/// Options of every search (lattice-specific ones are ignored by the other lattice).
struct SearchParams {
  GridHeuristic heuristic = GridHeuristic::Octile;
  double weight = 1.0;              ///< f = g + weight * h, weight >= 1
  std::uint64_t maxExpansions = 0;  ///< 0 = unlimited
  /// Polled every `checkInterval` expansions; returning true stops the search (Terminated).
  std::function<bool()> terminate;
  std::uint32_t checkInterval = 1024;
  /// Called at the same interval with (expansions so far, OPEN size).
  std::function<void(std::uint64_t, std::size_t)> progress;

  /// Extra travel cost per unit length of each lattice cell (row-major, lattice width x height,
  /// >= 0; +infinity: the cell is never entered), e.g. ClearanceCost::layer(); nullptr = lengths
  /// only (the default, bit for bit). A move of length L costs L x (1 + mean of the layer at its
  /// cells: both ends on the cell lattice; on the heading lattice the cells nearest to the points
  /// k/n of the move, k = 0..n, n = max(1, round(L))): never below its length, so every length
  /// heuristic stays admissible and consistent. Turns and connections are unchanged.
  const float* cellCost = nullptr;
  /// Heading lattice with a cellCost layer, a goal point and the octile or euclidean heuristic:
  /// the heuristic is the least cost to the goal over the lattice's 2-D relaxation
  /// (CostToGoHeuristic: the layer and its +infinity cells included), a tighter admissible and
  /// consistent bound than the norm, so the cost layer no longer widens the search. false = the
  /// norm (the same optimal cost; more expansions).
  bool costHeuristic = true;

  // ---- cell lattice ----
  int connectivity = 8;  ///< 4 or 8
  /// The heuristic is max(0, h - hOffset): admissible when any cell within hOffset (cells) of the
  /// target satisfies the goal test.
  double hOffset = 0.0;

  // ---- heading lattice ----
  int headings = 16;  ///< 8, 16 or 32
  bool reverse = true;
  double reverseCost = 1.0;  ///< >= 1, multiplies backward moves
  double turnCost = 0.0;     ///< >= 0, cell units per rad
  /// Secondary key only: backward travel counts as this much rotation [rad per cell].
  double reverseTieBreak = 0.0;
  /// Goal point in cell coordinates (cell (x, y) centred at (x, y)); without it h = 0.
  bool hasGoalPoint = false;
  double goalX = 0.0, goalY = 0.0;
  /// Nodes within this x-y distance [cells] of the goal point may satisfy isGoal.
  double goalRadius = 0.0;
};

/// The outcome of one search over states of type State.
template <class State>
struct SearchResult {
  SearchStatus status = SearchStatus::NoPath;
  /// Found: source .. goal. Otherwise the path to `closest` (empty if nothing was expanded).
  std::vector<State> path;
  double cost = std::numeric_limits<double>::infinity();  ///< g of the end (cell units)
  std::uint64_t expansions = 0;
  std::size_t maxOpenSize = 0;
  int source = -1;                  ///< index of the source the path starts from (heading lattice)
  int link = -1;                    ///< goal link used, -1 when the goal test accepted path.back()
  std::size_t sourcesAccepted = 0;  ///< sources that passed their lazy check
  /// Expanded state closest to the goal (the end of an approximate solution) and its distance
  /// [cells] (the domain's measure: octile on the cell lattice, Euclidean on the heading one).
  State closest{};
  double closestDistance = std::numeric_limits<double>::infinity();
  bool found() const { return status == SearchStatus::Found; }
};

/// Node record of the wide workspace (heading lattice).
struct SearchNode {
  double g;
  std::uint32_t stamp;    // == open: open this query; == open + 1: closed
  std::uint32_t parent;   // domain-defined parent code
  float secondary;        // tie-break key (e.g. total rotation)
  std::uint32_t heapPos;  // position in the heap while open
};
/// Node record of the narrow workspace (cell lattice: no secondary key; heap positions in their
/// own array): 16 B, as the flat GridAStar it replaced.
struct CellSearchNode {
  double g;
  std::uint32_t stamp;
  std::uint32_t parent;
};

/// Search memory reused across queries, reset by generation stamps, with one indexed 4-ary
/// min-heap on (quantised f, secondary, -g). Records are flat for up to kFlatStates ids (one
/// zero-filled allocation per map size: the OS maps its pages when the search first touches them,
/// so nothing proportional to the map is written per query, and a node access is one load), in
/// chunks of 2^14 ids allocated on first touch above that (heading lattices of huge maps; the
/// narrow layout is always flat, 20 B per id of address space, as the GridAStar it replaced).
/// Wide = false: 16-byte heap entries {f, g, 32-bit id} for domains whose ids fit 32 bits and
/// whose secondary key is always 0 (the cell lattice); true: 24-byte entries with the secondary
/// key and 64-bit ids (the heading lattice).
template <bool Wide>
class BasicSearchWorkspace {
 public:
  using Node = std::conditional_t<Wide, SearchNode, CellSearchNode>;
  BasicSearchWorkspace() = default;
  BasicSearchWorkspace(const BasicSearchWorkspace&) = delete;
  BasicSearchWorkspace& operator=(const BasicSearchWorkspace&) = delete;
  BasicSearchWorkspace(BasicSearchWorkspace&&) noexcept = default;
  BasicSearchWorkspace& operator=(BasicSearchWorkspace&&) noexcept = default;

  /// Sizes the records for ids [0, states). Keeps them when the size is unchanged; otherwise
  /// drops them (a new map). Throws InvalidArgument above kMaxStates (or 2^32 when !Wide).
  void reserve(std::size_t states) {
    if (states > kMaxStates || (!Wide && states > 0xffffffffull))
      throw InvalidArgument("SearchWorkspace: " + std::to_string(states) +
                            " states exceed the ceiling of " + (Wide ? "2^40" : "2^32"));
    if (states == states_ && (flat_ || !chunks_.empty())) return;
    states_ = states;
    flat_.reset();
    chunks_.clear();
    allocated_ = 0;
    open_ = 0;
    if (states <= kFlatStates || !Wide) {
      flat_.reset(static_cast<Node*>(std::calloc(states ? states : 1, sizeof(Node))));
      if (!flat_) throw std::bad_alloc();
      if constexpr (!Wide) {
        pos_.reset(static_cast<std::uint32_t*>(std::malloc((states ? states : 1) * 4)));
        if (!pos_) throw std::bad_alloc();
      }
    } else {
      chunks_.resize((states >> kChunkBits) + 1);
    }
  }
  std::size_t capacity() const { return states_; }
  /// Starts a query: a new generation, an empty heap. O(1) (a full reset every 2^31 queries).
  void begin() {
    if (open_ >= 0xfffffff0u) {  // two stamps per query; on wrap-around forget every record once
      if (flat_)
        for (std::size_t i = 0; i < states_; ++i) flat_.get()[i].stamp = 0;
      for (auto& c : chunks_)
        if (c)
          for (std::size_t i = 0; i <= kChunkMask; ++i) c[i].stamp = 0;
      open_ = 0;
    }
    open_ += 2;
    heapSize_ = 0;
  }

  static constexpr bool kWide = Wide;
  /// The flat records (the narrow layout is always flat), stable for a whole query.
  Node* flatRecords() { return flat_.get(); }
  /// The record of id (stamp older than this query when not reached yet).
  Node& node(std::size_t id) {
    if (!Wide || flat_) return flat_.get()[id];  // the narrow layout is always flat
    auto& c = chunks_[id >> kChunkBits];
    if (!c) allocate(c);
    return c[id & kChunkMask];
  }
  const Node* find(std::size_t id) const {
    if (flat_) return id < states_ ? &flat_.get()[id] : nullptr;
    const auto& c = chunks_[id >> kChunkBits];
    return c ? &c[id & kChunkMask] : nullptr;
  }
  static float secondaryOf(const Node& n) {
    if constexpr (Wide)
      return n.secondary;
    else
      return (void)n, 0.0f;
  }
  static void setSecondary(Node& n, float v) {
    if constexpr (Wide)
      n.secondary = v;
    else
      (void)n, (void)v;
  }
  std::uint32_t openStamp() const { return open_; }
  std::uint32_t closedStamp() const { return open_ + 1; }
  bool isOpen(const Node& n) const { return n.stamp == open_; }
  bool isClosed(const Node& n) const { return n.stamp == open_ + 1; }
  bool isReached(const Node& n) const { return n.stamp == open_ || n.stamp == open_ + 1; }

  // ---- heap ----
  struct WideEntry {
    std::uint64_t key;  // f quantised to 2^-20 cell: exact ties, so the tie-breaks work
    float secondary;
    float g;  // tie-break only (larger g first: finish a path before widening)
    std::size_t id;
  };
  struct NarrowEntry {
    std::uint64_t key;
    float g;
    std::uint32_t id;
  };
  using Entry = std::conditional_t<Wide, WideEntry, NarrowEntry>;
  static Entry makeEntry(std::uint64_t key, float secondary, float g, std::size_t id) {
    if constexpr (Wide)
      return {key, secondary, g, id};
    else
      return {key, g, static_cast<std::uint32_t>(id)};
  }
  static std::uint64_t quantise(double f) {
    return static_cast<std::uint64_t>(f * 1048576.0 + 0.5);
  }
  bool heapEmpty() const { return heapSize_ == 0; }
  std::size_t heapSize() const { return heapSize_; }
  /// Opens or improves `id` (the caller has set its g/parent/secondary and the open stamp).
  void pushOrDecrease(Node& n, bool wasOpen, const Entry& e) {
    (void)n;
    if (wasOpen)
      siftUp(posOf(n, e.id), e);
    else {
      if (heapSize_ == heap_.size()) heap_.resize(heap_.empty() ? 128 : heap_.size() * 2);
      siftUp(heapSize_++, e);
    }
  }
  Entry pop() {
    const Entry top = heap_[0];
    const Entry last = heap_[--heapSize_];
    const std::size_t n = heapSize_;
    if (n == 0) return top;
    Entry* h = heap_.data();
    std::size_t i = 0;
    for (;;) {
      const std::size_t c = 4 * i + 1;
      if (c >= n) break;
      std::size_t best = c;
      const std::size_t end = c + 4 < n ? c + 4 : n;
      for (std::size_t k = c + 1; k < end; ++k)
        if (before(h[k], h[best])) best = k;
      if (!before(h[best], last)) break;
      h[i] = h[best];
      setPos(h[i].id, i);
      i = best;
    }
    h[i] = last;
    setPos(last.id, i);
    return top;
  }

  /// Visits every id closed by the last query (ascending).
  template <class F>
  void forEachClosed(F&& f) const {
    if (flat_) {
      for (std::size_t id = 0; id < states_; ++id)
        if (flat_.get()[id].stamp == open_ + 1) f(id, flat_.get()[id]);
      return;
    }
    for (std::size_t c = 0; c < chunks_.size(); ++c) {
      if (!chunks_[c]) continue;
      for (std::size_t i = 0; i <= kChunkMask; ++i) {
        const std::size_t id = (c << kChunkBits) | i;
        if (id >= states_) break;
        if (chunks_[c][i].stamp == open_ + 1) f(id, chunks_[c][i]);
      }
    }
  }
  /// Bytes held by records (flat: the whole reservation, of which only touched pages are
  /// resident) and heap.
  std::size_t memoryBytes() const {
    const std::size_t records =
        flat_ ? states_ * (sizeof(Node) + (Wide ? 0 : 4))
              : allocated_ * (kChunkMask + 1) * sizeof(Node) + chunks_.size() * sizeof(chunks_[0]);
    return records + heap_.size() * sizeof(Entry);
  }
  /// Chunks allocated so far (0 in the flat layout).
  std::size_t chunksAllocated() const { return allocated_; }
  bool flat() const { return static_cast<bool>(flat_); }

  static constexpr std::size_t kMaxStates = std::size_t(1) << 40;
  /// Ids up to which the records are one flat allocation (24 B each: 384 MiB of address space
  /// at most, resident only where touched).
  static constexpr std::size_t kFlatStates = std::size_t(1) << 24;

 private:
  static constexpr std::size_t kChunkBits = 14;
  static constexpr std::size_t kChunkMask = (std::size_t(1) << kChunkBits) - 1;
  struct Free {
    void operator()(Node* p) const { std::free(p); }
  };
  struct FreeU32 {
    void operator()(std::uint32_t* p) const { std::free(p); }
  };
  // Short-circuit form: GCC selects the best child in pop() with conditional moves (measured:
  // ~10 % of a MovingAI search against the early-return form).
  static bool before(const Entry& a, const Entry& b) {
    if constexpr (Wide)
      return a.key < b.key || (a.key == b.key && (a.secondary < b.secondary ||
                                                  (a.secondary == b.secondary && a.g > b.g)));
    else
      return a.key < b.key || (a.key == b.key && a.g > b.g);
  }
  void allocate(std::unique_ptr<Node[]>& c) {
    c.reset(new Node[kChunkMask + 1]);
    for (std::size_t i = 0; i <= kChunkMask; ++i) c[i] = Node{};
    ++allocated_;
  }
  void siftUp(std::size_t i, const Entry& e) {
    Entry* h = heap_.data();
    while (i > 0) {
      const std::size_t parent = (i - 1) >> 2;
      if (!before(e, h[parent])) break;
      h[i] = h[parent];
      setPos(h[i].id, i);
      i = parent;
    }
    h[i] = e;
    setPos(e.id, i);
  }
  Node& at(std::size_t id) {
    return !Wide || flat_ ? flat_.get()[id] : chunks_[id >> kChunkBits][id & kChunkMask];
  }
  std::uint32_t posOf(Node& n, std::size_t id) const {
    if constexpr (Wide)
      return n.heapPos;
    else
      return (void)n, pos_.get()[id];
  }
  void setPos(std::size_t id, std::size_t i) {
    if constexpr (Wide)
      at(id).heapPos = static_cast<std::uint32_t>(i);
    else
      pos_.get()[id] = static_cast<std::uint32_t>(i);
  }

  std::size_t states_ = 0;
  std::unique_ptr<Node, Free> flat_;
  std::unique_ptr<std::uint32_t, FreeU32> pos_;  // narrow: heap positions (only valid when open)
  std::vector<std::unique_ptr<Node[]>> chunks_;
  std::size_t allocated_ = 0;
  std::vector<Entry> heap_;
  std::size_t heapSize_ = 0;
  std::uint32_t open_ = 0;
};

/// The heading lattice's workspace (wide entries) and the cell lattice's (16-byte entries).
using SearchWorkspace = BasicSearchWorkspace<true>;
using CellSearchWorkspace = BasicSearchWorkspace<false>;

/// What AStarSearch::run found; the domain turns it into a path.
struct SearchOutcome {
  SearchStatus status = SearchStatus::NoPath;
  bool found = false;
  std::size_t end = 0;  ///< the goal state (found)
  std::uint64_t expansions = 0;
  std::size_t maxOpenSize = 0;
  bool haveClosest = false;
  std::size_t closest = 0;  ///< expanded lattice state nearest the goal
  double closestDistance = std::numeric_limits<double>::infinity();
};

/// Costs equal within this tolerance [cells] are ties (sums of sqrt2 / sqrt5 steps in different
/// orders differ by rounding only).
constexpr double kSearchCostEps = 1e-9;

/// The engine. Domain concept:
///   std::size_t stateCount() const;
///   template <class Push> void seed(Push&& push);  // push(id, g, secondary, parentCode)
///   double heuristic(std::size_t id);               // unweighted, admissible, consistent
///   bool counts(std::size_t id) const;              // a lattice state (not a virtual node)
///   double closeness(std::size_t id);               // for approximate solutions
///   bool isGoal(std::size_t id, const Workspace::Node& n);
///   template <class Relax> void expand(std::size_t id, const Workspace::Node& n, Relax&& r);
///     relax(target, baseCost, dSecondary, parentCode, costFn): costFn() -> the real cost
///     (>= baseCost, +inf = invalid), called only when baseCost would improve the target.
/// A domain with `static constexpr bool kLazy = true` evaluates edges lazily (lazy A*,
/// Cohen et al.'s Lazy Weighted A*): expand() pushes successors at an optimistic cost without
/// the expensive check, and the engine asks `edgeValid(id, node, nodeOf)` of every popped node
/// before using it. An invalid edge discards that entry; `reopen(id, closedNode, push)` then
/// re-opens the node through its best other closed predecessor (whose relaxation the discarded
/// entry had pruned), so a node stays reachable through every valid parent and no closed node,
/// hence no returned path, rests on an unchecked edge.
template <class D, class = void>
struct IsLazyDomain : std::false_type {};
template <class D>
struct IsLazyDomain<D, std::void_t<decltype(D::kLazy)>> : std::bool_constant<D::kLazy> {};

template <class Domain, class Workspace>
SearchOutcome runAStar(Domain& dom, Workspace& ws, const SearchParams& p) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SearchOutcome out;
  ws.begin();
  const double w = p.weight;
  // Local copies: stores to u32 record fields could alias the workspace's own counters.
  const std::uint32_t open = ws.openStamp(), closedStamp = ws.closedStamp();
  using Node = typename Workspace::Node;
  // The narrow layout's records through a local pointer: the compiler cannot keep the
  // workspace's own pointer in a register across the record and heap stores.
  Node* const flat = Workspace::kWide ? nullptr : ws.flatRecords();
  auto nodeAt = [&ws, flat](std::size_t i) -> Node& {
    if constexpr (Workspace::kWide)
      return (void)flat, ws.node(i);
    else
      return (void)ws, flat[i];
  };
  auto better = [](double g, float s, const Node& n) {
    return g < n.g - kSearchCostEps ||
           (g <= n.g + kSearchCostEps && s < Workspace::secondaryOf(n) - 1e-6f);
  };
  // Step 1: OPEN <- sources.
  dom.seed([&](std::size_t id, double g, float sec, std::uint32_t code) {
    Node& n = ws.node(id);
    const bool wasOpen = ws.isOpen(n);
    if (wasOpen && !better(g, sec, n)) return;
    n.g = g;
    Workspace::setSecondary(n, sec);
    n.parent = code;
    n.stamp = open;
    ws.pushOrDecrease(n, wasOpen,
                      Workspace::makeEntry(Workspace::quantise(g + w * dom.heuristic(id)), sec,
                                           static_cast<float>(g), id));
  });
  if (ws.heapEmpty()) {
    out.status = SearchStatus::InvalidStart;
    return out;
  }
  const std::uint32_t interval = p.checkInterval ? p.checkInterval : 1024;
  const std::uint64_t maxExpansions = p.maxExpansions;  // a local: no reload after heap stores
  std::uint32_t countdown = interval;
  const bool callbacks = static_cast<bool>(p.terminate) || static_cast<bool>(p.progress);
  std::size_t maxOpen = ws.heapSize();
  double bestG = 0.0;
  while (!ws.heapEmpty()) {  // Step 2
    // Step 3: x = argmin f; CLOSE <- x.
    const typename Workspace::Entry top = ws.pop();
    const std::size_t id = top.id;
    Node& cur = nodeAt(id);
    if constexpr (IsLazyDomain<Domain>::value) {
      if (!dom.edgeValid(id, cur, [&](std::size_t i) -> const Node& { return ws.node(i); })) {
        cur.stamp = open - 1;  // not reached in this query: re-openable
        dom.reopen(
            id,
            [&](std::size_t i) -> const Node* {
              const Node& n = ws.node(i);
              return n.stamp == closedStamp ? &n : nullptr;
            },
            [&](double g, float sec, std::uint32_t code) {
              cur.g = g;
              Workspace::setSecondary(cur, sec);
              cur.parent = code;
              cur.stamp = open;
              ws.pushOrDecrease(cur, false,
                                Workspace::makeEntry(Workspace::quantise(g + w * dom.heuristic(id)),
                                                     sec, static_cast<float>(g), id));
            });
        continue;
      }
    }
    cur.stamp = closedStamp;
    const bool lattice = dom.counts(id);
    if (lattice) {
      ++out.expansions;
      const double d = dom.closeness(id);
      if (!out.haveClosest || d < out.closestDistance ||
          (d == out.closestDistance && cur.g < bestG)) {
        out.haveClosest = true;
        out.closestDistance = d;
        out.closest = id;
        bestG = cur.g;
      }
    }
    if (dom.isGoal(id, cur)) {
      out.found = true;
      out.status = SearchStatus::Found;
      out.end = id;
      break;
    }
    if (lattice) {
      if (maxExpansions && out.expansions >= maxExpansions) {
        out.status = SearchStatus::ExpansionLimit;
        break;
      }
      if (callbacks && --countdown == 0) {
        countdown = interval;
        if (p.progress) p.progress(out.expansions, ws.heapSize());
        if (p.terminate && p.terminate()) {
          out.status = SearchStatus::Terminated;
          break;
        }
      }
    }
    // Steps 4-10.
    const double g = cur.g;
    const float sec = Workspace::secondaryOf(cur);
    // relax(target, base, dSecondary, parentCode, costFn[, hFn]): hFn() = the target's
    // heuristic when the domain can compute it cheaper than from the id (called only on push).
    dom.expand(id, cur,
               [&](std::size_t t, double base, float dsec, std::uint32_t code, auto&& costFn,
                   auto... hKnown) {
                 Node& n = nodeAt(t);
                 if (n.stamp == closedStamp) return;  // Step 6
                 const bool wasOpen = n.stamp == open;
                 double ng = g + base;  // Step 7
                 const float ns = sec + dsec;
                 if (wasOpen && !better(ng, ns, n)) return;  // Steps 8-9: k = false
                 const double c = costFn();
                 if (!(c < kInf)) return;
                 if (c != base) {
                   ng = g + c;
                   if (wasOpen && !better(ng, ns, n)) return;
                 }
                 n.g = ng;  // Step 10
                 Workspace::setSecondary(n, ns);
                 n.parent = code;
                 n.stamp = open;
                 double ht;
                 if constexpr (sizeof...(hKnown) > 0)
                   ht = (hKnown(), ...);
                 else
                   ht = dom.heuristic(t);
                 ws.pushOrDecrease(n, wasOpen,
                                   Workspace::makeEntry(Workspace::quantise(ng + w * ht), ns,
                                                        static_cast<float>(ng), t));
               });
    if (ws.heapSize() > maxOpen) maxOpen = ws.heapSize();
  }
  if (!out.found && out.status == SearchStatus::NoPath && ws.heapEmpty())
    out.status = SearchStatus::NoPath;  // Step 2: OPEN exhausted
  out.maxOpenSize = maxOpen;
  return out;
}

/// Validates the common parameters; throws InvalidArgument naming `who`.
void checkSearchParams(const SearchParams& p, const char* who);

}  // namespace wmrnav
