// MovingAI grid benchmark formats (movingai.com/benchmarks): octile .map files and version-1
// .scen scenario files.
//
// Map semantics: '.', 'G' and 'S' are passable, anything else ('@', 'O', 'T', 'W', ...) blocked.
// Resolution 1, origin (0, 0); text row k is grid row cy = k (no flip), column c is cx = c, so
// .scen coordinates are used as given and cell (x, y) covers [x, x+1) x [y, y+1).
// CRLF line endings and a missing final newline are accepted.
#pragma once

#include <string>
#include <vector>

#include "wmrnav/scene/OccupancyGrid.h"

namespace wmrnav {

/// One scenario line of a .scen file.
struct MovingAiQuery {
  int line = 0;  ///< 1-based line number in the .scen file
  int bucket = 0;
  std::string map;
  int mapWidth = 0, mapHeight = 0;
  int startX = 0, startY = 0, goalX = 0, goalY = 0;
  double optimalLength = 0.0;
};

/// Throws ParseError (file, line, problem) on malformed input.
OccupancyGrid loadMovingAiMap(const std::string& path);
std::vector<MovingAiQuery> loadMovingAiScenarios(const std::string& path);

}  // namespace wmrnav
