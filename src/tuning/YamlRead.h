// Private yaml-cpp helpers of the tuning module: every failure is a ParseError with file and
// "line:column" (1-based) of the offending node.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/Yaml.h"

namespace wmrnav::tuning_detail {

inline std::string where(const YAML::Node& n) { return yamlPosition(n); }

[[noreturn]] inline void fail(const std::string& file, const YAML::Node& at,
                              const std::string& msg) {
  throw ParseError(file, where(at), msg);
}

inline void requireMap(const std::string& file, const YAML::Node& n, const std::string& what,
                       std::initializer_list<const char*> allowed) {
  if (!n.IsMap()) fail(file, n, what + ": expected a map");
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok |= key == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(file, kv.first, what + ": unknown key '" + key + "' (allowed: " + list + ")");
    }
  }
}

inline double number(const std::string& file, const YAML::Node& n, const std::string& what) {
  double v = 0.0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    fail(file, n, what + ": expected a finite number");
  return v;
}

inline long long integer(const std::string& file, const YAML::Node& n, const std::string& what,
                         long long lo, long long hi) {
  long long v = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v))
    fail(file, n, what + ": expected an integer");
  if (v < lo || v > hi)
    fail(file, n, what + ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

inline std::string string(const std::string& file, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(file, n, what + ": expected a string");
  return n.Scalar();
}

inline bool boolean(const std::string& file, const YAML::Node& n, const std::string& what) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
    fail(file, n, what + ": expected true or false");
  return v;
}

}  // namespace wmrnav::tuning_detail
