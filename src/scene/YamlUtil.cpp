#include "YamlUtil.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "TextUtil.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Yaml.h"

namespace wmrnav::detail {

YamlFile::YamlFile(std::string path) : path_(std::move(path)) {
  const std::string text = readFile(path_);
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ParseError(path_,
                     std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1),
                     "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ParseError(path_, "", std::string("YAML error: ") + e.what());
  }
}

std::string YamlFile::position(const YAML::Node& n) { return yamlPosition(n); }

void YamlFile::fail(const YAML::Node& at, const std::string& message) const {
  throw ParseError(path_, position(at), message);
}

void YamlFile::requireMap(const YAML::Node& n, const std::string& what,
                          std::initializer_list<const char*> allowed) const {
  if (!n.IsMap()) fail(n, what + ": expected a mapping of keys");
  std::set<std::string> seen;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) fail(kv.first, what + ": keys must be plain strings");
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      fail(kv.first, (what.empty() ? std::string() : what + ": ") + "unknown key '" + key +
                         "' (allowed: " + list + ")");
    }
    if (!seen.insert(key).second) fail(kv.first, what + ": duplicate key '" + key + "'");
  }
}

YAML::Node YamlFile::required(const YAML::Node& parent, const char* key,
                              const std::string& what) const {
  YAML::Node n = parent[key];
  if (!n.IsDefined() || n.IsNull()) fail(parent, what + " is required");
  return n;
}

double YamlFile::number(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar()) fail(n, what + ": expected a number");
  double v = 0.0;
  // Our own strict parse: YAML's .nan/.inf spellings and anything non-numeric are rejected.
  const std::string& s = n.Scalar();
  if (!parseDouble(s, v)) {
    const std::string t(trim(s));
    const bool nonFinite =
        t.find("nan") != std::string::npos || t.find("NaN") != std::string::npos ||
        t.find("NAN") != std::string::npos || t.find("inf") != std::string::npos ||
        t.find("Inf") != std::string::npos || t.find("INF") != std::string::npos;
    fail(n, what + (nonFinite ? ": number must be finite, got '" : ": expected a number, got '") +
                s + "'");
  }
  return v;
}

bool YamlFile::boolean(const YAML::Node& n, const std::string& what) const {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "0") return false;
    if (s == "1") return true;
    bool b = false;
    if (YAML::convert<bool>::decode(n, b)) return b;
  }
  fail(n, what + ": expected true/false (or 0/1)");
}

std::string YamlFile::string(const YAML::Node& n, const std::string& what) const {
  if (!n.IsScalar() || n.Scalar().empty()) fail(n, what + ": expected a non-empty string");
  return n.Scalar();
}

std::vector<double> YamlFile::numbers(const YAML::Node& n, const std::string& what,
                                      std::size_t minSize, std::size_t maxSize) const {
  if (!n.IsSequence()) fail(n, what + ": expected a list of numbers");
  if (n.size() < minSize || n.size() > maxSize) {
    const std::string want = minSize == maxSize
                                 ? std::to_string(minSize)
                                 : std::to_string(minSize) + " to " + std::to_string(maxSize);
    fail(n, what + ": expected " + want + " numbers, got " + std::to_string(n.size()));
  }
  std::vector<double> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(number(n[i], what + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<Eigen::Vector2d> YamlFile::points(const YAML::Node& n, const std::string& what) const {
  if (!n.IsSequence()) fail(n, what + ": expected a list of [x, y] pairs");
  std::vector<Eigen::Vector2d> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const auto xy = numbers(n[i], what + "[" + std::to_string(i) + "]", 2, 2);
    out.emplace_back(xy[0], xy[1]);
  }
  return out;
}

std::string YamlFile::resolve(const std::string& rel) const {
  const std::filesystem::path p(rel);
  if (p.is_absolute()) return p.string();
  return (std::filesystem::path(path_).parent_path() / p).lexically_normal().string();
}

}  // namespace wmrnav::detail
