#include "wmrnav/planning/AStarSearch.h"

#include <algorithm>
#include <cctype>

namespace wmrnav {

GridHeuristic parseGridHeuristic(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (n == "octile") return GridHeuristic::Octile;
  if (n == "euclidean") return GridHeuristic::Euclidean;
  if (n == "manhattan") return GridHeuristic::Manhattan;
  if (n == "zero" || n == "dijkstra") return GridHeuristic::Zero;
  throw InvalidArgument("unknown heuristic '" + name +
                        "' (expected octile, euclidean, manhattan or zero)");
}

const char* toString(GridHeuristic h) {
  switch (h) {
    case GridHeuristic::Octile:
      return "octile";
    case GridHeuristic::Euclidean:
      return "euclidean";
    case GridHeuristic::Manhattan:
      return "manhattan";
    case GridHeuristic::Zero:
      return "zero";
  }
  return "?";
}

const char* toString(SearchStatus s) {
  switch (s) {
    case SearchStatus::Found:
      return "found";
    case SearchStatus::NoPath:
      return "no path";
    case SearchStatus::ExpansionLimit:
      return "expansion limit";
    case SearchStatus::Terminated:
      return "terminated";
    case SearchStatus::InvalidStart:
      return "invalid start";
    case SearchStatus::InvalidGoal:
      return "invalid goal";
  }
  return "?";
}

void checkSearchParams(const SearchParams& p, const char* who) {
  const std::string w(who);
  if (!(p.weight >= 1.0) || !std::isfinite(p.weight))
    throw InvalidArgument(w + ": weight must be finite and >= 1, got " + std::to_string(p.weight));
  if (!(p.hOffset >= 0.0)) throw InvalidArgument(w + ": hOffset must be >= 0");
}

void SearchWorkspace::reserve(std::size_t states) {
  if (states > kMaxStates)
    throw InvalidArgument("SearchWorkspace: " + std::to_string(states) +
                          " states exceed the ceiling of 2^40");
  if (states == states_) return;
  states_ = states;
  chunks_.clear();
  chunks_.resize((states >> kChunkBits) + 1);
  allocated_ = 0;
  open_ = 0;
}

void SearchWorkspace::begin() {
  // Two stamps per query (open, closed); on wrap-around forget every record once.
  if (open_ >= 0xfffffff0u) {
    for (auto& c : chunks_)
      if (c)
        for (std::size_t i = 0; i <= kChunkMask; ++i) c[i].stamp = 0;
    open_ = 0;
  }
  open_ += 2;
  heapSize_ = 0;
}

void SearchWorkspace::allocate(std::unique_ptr<SearchNode[]>& c) {
  c.reset(new SearchNode[kChunkMask + 1]);
  for (std::size_t i = 0; i <= kChunkMask; ++i) c[i] = SearchNode{0.0, 0u, 0u, 0.0f, 0u};
  ++allocated_;
}

std::size_t SearchWorkspace::memoryBytes() const {
  return allocated_ * (kChunkMask + 1) * sizeof(SearchNode) + chunks_.size() * sizeof(chunks_[0]) +
         heap_.size() * sizeof(Entry);
}

void SearchWorkspace::siftUp(std::size_t i, const Entry& e) {
  while (i > 0) {
    const std::size_t parent = (i - 1) >> 2;
    if (!before(e, heap_[parent])) break;
    heap_[i] = heap_[parent];
    at(heap_[i].id).heapPos = static_cast<std::uint32_t>(i);
    i = parent;
  }
  heap_[i] = e;
  at(e.id).heapPos = static_cast<std::uint32_t>(i);
}

SearchWorkspace::Entry SearchWorkspace::pop() {
  const Entry top = heap_[0];
  const Entry last = heap_[--heapSize_];
  const std::size_t n = heapSize_;
  if (n == 0) return top;
  std::size_t i = 0;
  for (;;) {
    const std::size_t c = 4 * i + 1;
    if (c >= n) break;
    std::size_t best = c;
    const std::size_t end = c + 4 < n ? c + 4 : n;
    for (std::size_t k = c + 1; k < end; ++k)
      if (before(heap_[k], heap_[best])) best = k;
    if (!before(heap_[best], last)) break;
    heap_[i] = heap_[best];
    at(heap_[i].id).heapPos = static_cast<std::uint32_t>(i);
    i = best;
  }
  heap_[i] = last;
  at(last.id).heapPos = static_cast<std::uint32_t>(i);
  return top;
}

}  // namespace wmrnav
