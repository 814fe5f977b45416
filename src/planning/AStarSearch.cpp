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
  // The name is turned into a string only on error: this runs once per query, and a
  // MovingAI query can be a few microseconds.
  if (!(p.weight >= 1.0) || !std::isfinite(p.weight))
    throw InvalidArgument(std::string(who) + ": weight must be finite and >= 1, got " +
                          std::to_string(p.weight));
  if (!(p.hOffset >= 0.0)) throw InvalidArgument(std::string(who) + ": hOffset must be >= 0");
}

}  // namespace wmrnav
