#include "wmrnav/scene/SvgLoader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <pugixml.hpp>

#include "TextUtil.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

/// Byte offset -> 1-based line number.
class LineIndex {
 public:
  explicit LineIndex(const std::string& data) {
    for (std::size_t i = 0; i < data.size(); ++i)
      if (data[i] == '\n') breaks_.push_back(i);
  }
  int line(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return 1 + static_cast<int>(std::lower_bound(breaks_.begin(), breaks_.end(),
                                                 static_cast<std::size_t>(offset)) -
                                breaks_.begin());
  }

 private:
  std::vector<std::size_t> breaks_;
};

std::string localName(const char* name) {
  const char* colon = std::strrchr(name, ':');
  return colon ? colon + 1 : name;
}

std::string describe(const pugi::xml_node& n, int line) {
  std::string s = "<" + std::string(n.name());
  if (const auto id = n.attribute("id")) s += " id='" + std::string(id.value()) + "'";
  return s + "> (line " + std::to_string(line) + ")";
}

/// Scanner over an SVG number list (path data, transform arguments): commas count as spaces.
class NumberScanner {
 public:
  explicit NumberScanner(const char* s) : s_(s) {}
  void skipSeparators() {
    while (*s_ && (std::isspace(static_cast<unsigned char>(*s_)) || *s_ == ',')) ++s_;
  }
  bool atEnd() {
    skipSeparators();
    return *s_ == '\0';
  }
  char peek() {
    skipSeparators();
    return *s_;
  }
  void advance() { ++s_; }
  bool atNumber() {
    const char c = peek();
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
  }
  /// Parses one number; false when the text there is not a number or not finite.
  bool number(double& v) {
    skipSeparators();
    // SVG numbers: sign, digits, '.', digits, exponent. "1.5.5" is 1.5 then .5; "1-2" is 1, -2.
    const char* p = s_;
    if (*p == '+' || *p == '-') ++p;
    bool digits = false, dot = false;
    while (std::isdigit(static_cast<unsigned char>(*p)) || (*p == '.' && !dot)) {
      if (*p == '.')
        dot = true;
      else
        digits = true;
      ++p;
    }
    if (!digits) return false;
    if (*p == 'e' || *p == 'E') {
      const char* q = p + 1;
      if (*q == '+' || *q == '-') ++q;
      if (std::isdigit(static_cast<unsigned char>(*q))) {
        while (std::isdigit(static_cast<unsigned char>(*q))) ++q;
        p = q;
      }
    }
    if (!detail::parseDouble(std::string_view(s_, static_cast<std::size_t>(p - s_)), v))
      return false;
    s_ = p;
    return true;
  }
  std::string rest() const { return std::string(s_).substr(0, 20); }

 private:
  const char* s_;
};

/// Sum of translate() transforms on `n` and its ancestors; any other transform is an error.
Eigen::Vector2d accumulatedTranslation(const std::string& file, const pugi::xml_node& n,
                                       const LineIndex& lines) {
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  for (pugi::xml_node e = n; e && e.type() == pugi::node_element; e = e.parent()) {
    const pugi::xml_attribute a = e.attribute("transform");
    if (!a) continue;
    const std::string pos = describe(e, lines.line(e.offset_debug()));
    const char* s = a.value();
    while (true) {
      while (*s && (std::isspace(static_cast<unsigned char>(*s)) || *s == ',')) ++s;
      if (!*s) break;
      if (std::strncmp(s, "translate", 9) != 0)
        throw ParseError(file, pos,
                         "unsupported transform '" + std::string(a.value()) +
                             "' (only translate(tx[,ty]) is supported)");
      s += 9;
      while (std::isspace(static_cast<unsigned char>(*s))) ++s;
      if (*s != '(')
        throw ParseError(file, pos, "malformed transform '" + std::string(a.value()) + "'");
      const char* close = std::strchr(s, ')');
      if (!close)
        throw ParseError(file, pos, "malformed transform '" + std::string(a.value()) + "'");
      const std::string args(s + 1, close);
      NumberScanner sc(args.c_str());
      double v[2] = {0.0, 0.0};
      int k = 0;
      while (!sc.atEnd()) {
        if (k == 2 || !sc.number(v[k]))
          throw ParseError(file, pos, "malformed transform '" + std::string(a.value()) + "'");
        ++k;
      }
      if (k == 0)
        throw ParseError(file, pos, "malformed transform '" + std::string(a.value()) + "'");
      t += Eigen::Vector2d(v[0], v[1]);
      s = close + 1;
    }
  }
  return t;
}

/// Path data -> page-coordinate vertices (y down), duplicates kept.
std::vector<Eigen::Vector2d> parsePathData(const std::string& file, const std::string& pos,
                                           const char* d) {
  std::vector<Eigen::Vector2d> out;
  NumberScanner sc(d);
  Eigen::Vector2d cur(0.0, 0.0), subStart(0.0, 0.0);
  char cmd = 0;
  const auto bad = [&](const std::string& why) {
    throw ParseError(file, pos, "path data: " + why);
  };
  const auto num = [&](double& v) {
    if (!sc.number(v)) bad("expected a number at '" + sc.rest() + "'");
  };
  while (!sc.atEnd()) {
    if (!sc.atNumber()) {
      const char c = sc.peek();
      sc.advance();
      if (c == 'Z' || c == 'z') {
        cur = subStart;
        cmd = 0;  // numbers after z need a new command
        continue;
      }
      if (!std::strchr("MmLlHhVv", c)) {
        if (std::strchr("CcSsQqTtAa", c))
          bad(std::string("curve command '") + c + "' is not supported (only M L H V Z)");
        bad(std::string("unknown command '") + c + "'");
      }
      cmd = c;
      if (!sc.atNumber()) bad(std::string("command '") + c + "' without coordinates");
      continue;
    }
    double x = 0.0, y = 0.0;
    switch (cmd) {
      case 'M':
      case 'm':
        num(x);
        num(y);
        cur = cmd == 'm' ? Eigen::Vector2d(cur + Eigen::Vector2d(x, y)) : Eigen::Vector2d(x, y);
        subStart = cur;
        cmd = cmd == 'm' ? 'l' : 'L';  // implicit line-tos follow a move-to
        break;
      case 'L':
        num(x);
        num(y);
        cur = {x, y};
        break;
      case 'l':
        num(x);
        num(y);
        cur += Eigen::Vector2d(x, y);
        break;
      case 'H':
        num(x);
        cur.x() = x;
        break;
      case 'h':
        num(x);
        cur.x() += x;
        break;
      case 'V':
        num(y);
        cur.y() = y;
        break;
      case 'v':
        num(y);
        cur.y() += y;
        break;
      default:
        bad("coordinates without a command");
    }
    out.push_back(cur);
  }
  return out;
}

/// Collects every <path> in document order. pugixml's walker is iterative, so absurdly deep
/// nesting cannot overflow the stack.
class PathCollector : public pugi::xml_tree_walker {
 public:
  PathCollector(const std::string& file, const LineIndex& lines, std::vector<SvgPath>& out)
      : file_(file), lines_(lines), out_(out) {}
  bool for_each(pugi::xml_node& c) override {
    if (c.type() != pugi::node_element || localName(c.name()) != "path") return true;
    SvgPath p;
    p.line = lines_.line(c.offset_debug());
    p.id = c.attribute("id").value();
    const std::string pos = describe(c, p.line);
    const pugi::xml_attribute d = c.attribute("d");
    if (!d) throw ParseError(file_, pos, "path has no 'd' attribute");
    const Eigen::Vector2d t = accumulatedTranslation(file_, c, lines_);
    for (const auto& v : parsePathData(file_, pos, d.value()))
      p.vertices.emplace_back(v.x() + t.x(), -(v.y() + t.y()));  // SVG y is down
    if (p.vertices.empty()) throw ParseError(file_, pos, "path data has no vertices");
    out_.push_back(std::move(p));
    return true;
  }

 private:
  const std::string& file_;
  const LineIndex& lines_;
  std::vector<SvgPath>& out_;
};

std::string pathPosition(const SvgPath& p) {
  std::string s = "<path";
  if (!p.id.empty()) s += " id='" + p.id + "'";
  return s + "> (line " + std::to_string(p.line) + ")";
}

}  // namespace

std::vector<SvgPath> readSvgPaths(const std::string& path) {
  const std::string data = detail::readFile(path);
  const LineIndex lines(data);
  pugi::xml_document doc;
  const pugi::xml_parse_result r =
      doc.load_buffer(data.data(), data.size(), pugi::parse_default, pugi::encoding_auto);
  if (!r)
    throw ParseError(path, lines.line(r.offset), std::string("XML error: ") + r.description());
  const pugi::xml_node root = doc.document_element();
  if (!root || localName(root.name()) != "svg")
    throw ParseError(path, root ? lines.line(root.offset_debug()) : 0,
                     "not an SVG document (root element is not <svg>)");
  std::vector<SvgPath> out;
  PathCollector collector(path, lines, out);
  doc.traverse(collector);
  return out;
}

std::vector<Polygon> loadSvgObstacles(const std::string& path) {
  const auto paths = readSvgPaths(path);
  std::vector<Polygon> out;
  out.reserve(paths.size());
  for (const auto& p : paths) {
    // Bench-MR replaces every (numerically) non-convex path by its hull; we always take it.
    Polygon hull = Polygon(p.vertices).convexHull();
    if (const std::string why = hull.invalidReason(); !why.empty())
      throw ParseError(path, pathPosition(p), "degenerate obstacle: " + why);
    hull.normalise();
    out.push_back(std::move(hull));
  }
  return out;
}

Polygon loadSvgFootprint(const std::string& path) {
  const auto paths = readSvgPaths(path);
  if (paths.empty()) throw ParseError(path, "", "no <path> element for the footprint");
  const SvgPath& first = paths.front();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& v : first.vertices) mean += v;
  mean /= static_cast<double>(first.vertices.size());
  Polygon fp = Polygon(first.vertices).translated(-mean);
  fp.normalise();  // after the mean, so that duplicates weigh in as in Bench-MR
  if (const std::string why = fp.invalidReason(); !why.empty())
    throw ParseError(path, pathPosition(first), "invalid footprint: " + why);
  return fp;
}

}  // namespace wmrnav
