#include "wmrnav/core/Yaml.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/Text.h"

namespace wmrnav {

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(source, e.mark.is_null() ? 0 : e.mark.line + 1, e.msg);
  }
}

int yamlLine(const YAML::Node& n) {
  if (!n.IsDefined() || n.Mark().is_null()) return 0;
  return n.Mark().line + 1;
}

std::string yamlPosition(const YAML::Node& n) {
  if (!n.IsDefined() || n.Mark().is_null()) return {};
  return std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1);
}

void readNumberMap(const YAML::Node& root, const std::string& source, const std::string& what,
                   const std::map<std::string, double*>& fields, const NumberCheck& check) {
  if (root.IsNull()) return;
  if (!root.IsMap())
    throw ParseError(source, std::max(1, yamlLine(root)), what + ": expected a map");
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const int line = yamlLine(kv.first);
    if (!kv.first.IsScalar())
      throw ParseError(source, line, what + ": a key must be a name, not a list or map");
    const std::string key = kv.first.Scalar();
    auto it = fields.find(key);
    if (it == fields.end()) {
      std::string known;
      for (const auto& [k, _] : fields) known += (known.empty() ? "" : ", ") + k;
      throw ParseError(source, line, "unknown key '" + key + "' (" + known + ")");
    }
    // yaml-cpp keeps both entries of a repeated key; "last wins" would hide a typo.
    if (!seen.insert(key).second) throw ParseError(source, line, "duplicate key '" + key + "'");
    double v = 0.0;
    if (!kv.second.IsScalar() || !YAML::convert<double>::decode(kv.second, v))
      throw ParseError(source, line, key + ": expected a number");
    if (check)
      if (const std::string why = check(key, v); !why.empty())
        throw ParseError(source, line, key + " " + why);
    *it->second = v;
  }
}

YamlFile::YamlFile(std::string path) : path_(std::move(path)) {
  const std::string text = readWholeFile(path_);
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

void YamlFile::fail(const YAML::Node& at, const std::string& message) const {
  throw ParseError(path_, position(at), message);
}

void YamlFile::fail(const std::string& message) const { throw ParseError(path_, "", message); }

void YamlFile::requireMap(const YAML::Node& n, const std::string& what,
                          std::initializer_list<const char*> allowed) const {
  if (!n.IsMap()) fail(n, what + ": expected a mapping of keys");
  std::set<std::string> seen;
  for (const auto& kv : n) {
    const std::string key = this->key(kv.first, what);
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

std::string YamlFile::key(const YAML::Node& k, const std::string& what) const {
  // yaml-cpp's own message for a list key would be "bad conversion".
  if (!k.IsScalar()) fail(k, what + ": a key must be a plain name, not a list or mapping");
  return k.Scalar();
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

long long YamlFile::integer(const YAML::Node& n, const std::string& what, long long lo,
                            long long hi) const {
  double v = 0.0;
  if (!n.IsScalar() || !parseDouble(n.Scalar(), v) || v != std::floor(v))
    fail(n, what + ": expected " + (lo >= 1 ? "a positive integer" : "an integer") + ", got '" +
                (n.IsScalar() ? n.Scalar() : std::string("a list or mapping")) + "'");
  if (v < static_cast<double>(lo) || v > static_cast<double>(hi))
    fail(n, what + ": " + n.Scalar() + " is out of range [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
  return static_cast<long long>(v);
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

std::string YamlFile::filePath(const YAML::Node& n, const std::string& what) const {
  const std::string s = string(n, what);
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (s.compare(i, 2, "${") == 0) {
      const auto close = s.find('}', i);
      if (close == std::string::npos) fail(n, what + ": unterminated ${");
      const std::string var = s.substr(i + 2, close - i - 2);
      const char* val = std::getenv(var.c_str());
      if (!val) fail(n, what + ": environment variable " + var + " is not set");
      out += val;
      i = close + 1;
    } else {
      out += s[i++];
    }
  }
  return resolve(out);
}

}  // namespace wmrnav
