#include "wmrnav/scene/MovingAi.h"

#include <string_view>

#include "TextUtil.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

/// Splits a buffer into lines without copying; strips a trailing '\r' (CRLF files) and accepts
/// a missing final newline.
class LineReader {
 public:
  explicit LineReader(std::string_view data) : data_(data) {}
  bool next(std::string_view& line) {
    if (pos_ >= data_.size()) return false;
    std::size_t end = data_.find('\n', pos_);
    if (end == std::string_view::npos) end = data_.size();
    line = data_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++lineNo_;
    return true;
  }
  int lineNo() const { return lineNo_; }

 private:
  std::string_view data_;
  std::size_t pos_ = 0;
  int lineNo_ = 0;
};

/// "key value" header line; returns the value or throws.
std::string_view headerValue(const std::string& path, int line, std::string_view text,
                             std::string_view key) {
  text = detail::trim(text);
  if (text.size() <= key.size() || text.substr(0, key.size()) != key ||
      (text[key.size()] != ' ' && text[key.size()] != '\t'))
    throw ParseError(
        path, line, "expected '" + std::string(key) + " <value>', got '" + std::string(text) + "'");
  return detail::trim(text.substr(key.size()));
}

int headerDimension(const std::string& path, int line, std::string_view value,
                    std::string_view key) {
  long long v = 0;
  if (!detail::parseInt(value, v) || v <= 0 || v > 1000000)
    throw ParseError(
        path, line,
        "bad " + std::string(key) + " '" + std::string(value) + "' (expected a positive integer)");
  return static_cast<int>(v);
}

}  // namespace

OccupancyGrid loadMovingAiMap(const std::string& path) {
  const std::string data = detail::readFile(path);
  LineReader lines(data);
  std::string_view line;

  if (!lines.next(line)) throw ParseError(path, "", "empty file (expected 'type octile')");
  const std::string_view type = headerValue(path, lines.lineNo(), line, "type");
  if (type != "octile")
    throw ParseError(path, lines.lineNo(),
                     "unsupported map type '" + std::string(type) + "' (expected octile)");

  // height and width are specified in this order, but accept either order.
  int height = 0, width = 0;
  for (int k = 0; k < 2; ++k) {
    if (!lines.next(line)) throw ParseError(path, "", "truncated header (expected height/width)");
    const std::string_view t = detail::trim(line);
    if (t.substr(0, 6) == "height" && height == 0) {
      height = headerDimension(path, lines.lineNo(), headerValue(path, lines.lineNo(), t, "height"),
                               "height");
    } else if (t.substr(0, 5) == "width" && width == 0) {
      width = headerDimension(path, lines.lineNo(), headerValue(path, lines.lineNo(), t, "width"),
                              "width");
    } else {
      throw ParseError(path, lines.lineNo(),
                       "expected 'height <H>' or 'width <W>', got '" + std::string(t) + "'");
    }
  }
  if (!lines.next(line)) throw ParseError(path, "", "truncated header (expected 'map')");
  if (detail::trim(line) != "map")
    throw ParseError(path, lines.lineNo(), "expected 'map', got '" + std::string(line) + "'");

  // Each row needs at least W bytes: refuse a garbled header before allocating its grid.
  if (static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > data.size())
    throw ParseError(path, lines.lineNo(),
                     "header promises " + std::to_string(height) + " x " + std::to_string(width) +
                         " cells but the file has only " + std::to_string(data.size()) + " bytes");
  OccupancyGrid grid(width, height, 1.0, {0.0, 0.0}, CellState::Free);
  auto& cells = grid.data();
  for (int cy = 0; cy < height; ++cy) {
    if (!lines.next(line))
      throw ParseError(path, lines.lineNo() + 1,
                       "expected " + std::to_string(height) + " map rows, file ends after " +
                           std::to_string(cy));
    if (line.size() != static_cast<std::size_t>(width))
      throw ParseError(path, lines.lineNo(),
                       "map row " + std::to_string(cy) + " has " + std::to_string(line.size()) +
                           " characters, expected " + std::to_string(width));
    std::uint8_t* row = cells.data() + static_cast<std::size_t>(cy) * width;
    for (int cx = 0; cx < width; ++cx) {
      const char c = line[static_cast<std::size_t>(cx)];
      const bool passable = c == '.' || c == 'G' || c == 'S';
      row[cx] = static_cast<std::uint8_t>(passable ? CellState::Free : CellState::Occupied);
    }
  }
  while (lines.next(line)) {
    if (!detail::trim(line).empty())
      throw ParseError(path, lines.lineNo(),
                       "more map rows than the header's height " + std::to_string(height));
  }
  return grid;
}

std::vector<MovingAiQuery> loadMovingAiScenarios(const std::string& path) {
  const std::string data = detail::readFile(path);
  LineReader lines(data);
  std::string_view line;
  if (!lines.next(line)) throw ParseError(path, "", "empty file (expected 'version 1')");
  {
    const std::string_view v = headerValue(path, 1, line, "version");
    double ver = 0.0;
    if (!detail::parseDouble(v, ver) || ver != 1.0)
      throw ParseError(
          path, 1,
          "unsupported scenario version '" + std::string(v) + "' (only version 1 is supported)");
  }

  std::vector<MovingAiQuery> out;
  out.reserve(data.size() / 48);
  std::string_view fields[9];
  while (lines.next(line)) {
    if (detail::trim(line).empty()) continue;
    const int ln = lines.lineNo();
    std::size_t n = 0, pos = 0;
    while (true) {
      const std::size_t tab = line.find('\t', pos);
      if (n == 9) throw ParseError(path, ln, "too many fields (expected 9 tab-separated)");
      fields[n++] = line.substr(pos, tab == std::string_view::npos ? tab : tab - pos);
      if (tab == std::string_view::npos) break;
      pos = tab + 1;
    }
    if (n != 9)
      throw ParseError(path, ln, "expected 9 tab-separated fields, got " + std::to_string(n));
    MovingAiQuery q;
    q.line = ln;
    q.map = std::string(detail::trim(fields[1]));
    long long iv[7];
    const int intIdx[7] = {0, 2, 3, 4, 5, 6, 7};
    const char* names[7] = {"bucket",  "map width", "map height", "start x",
                            "start y", "goal x",    "goal y"};
    for (int k = 0; k < 7; ++k) {
      if (!detail::parseInt(fields[intIdx[k]], iv[k]) || iv[k] < 0 || iv[k] > 100000000)
        throw ParseError(path, ln,
                         std::string("bad ") + names[k] + " '" + std::string(fields[intIdx[k]]) +
                             "' (expected a non-negative integer)");
    }
    q.bucket = static_cast<int>(iv[0]);
    q.mapWidth = static_cast<int>(iv[1]);
    q.mapHeight = static_cast<int>(iv[2]);
    q.startX = static_cast<int>(iv[3]);
    q.startY = static_cast<int>(iv[4]);
    q.goalX = static_cast<int>(iv[5]);
    q.goalY = static_cast<int>(iv[6]);
    if (!detail::parseDouble(fields[8], q.optimalLength) || q.optimalLength < 0.0)
      throw ParseError(path, ln,
                       "bad optimal length '" + std::string(fields[8]) +
                           "' (expected a finite non-negative number)");
    if (q.startX >= q.mapWidth || q.goalX >= q.mapWidth || q.startY >= q.mapHeight ||
        q.goalY >= q.mapHeight)
      throw ParseError(path, ln, "start or goal outside the stated map size");
    out.push_back(std::move(q));
  }
  return out;
}

}  // namespace wmrnav
