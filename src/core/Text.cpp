#include "wmrnav/core/Text.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace wmrnav {

std::string_view trim(std::string_view s) {
  const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && ws(s.front())) s.remove_prefix(1);
  while (!s.empty() && ws(s.back())) s.remove_suffix(1);
  return s;
}

bool parseInt(std::string_view s, long long& out) {
  s = trim(s);
  if (s.empty() || s.size() > 30) return false;
  const std::string buf(s);  // strtoll needs a terminated string
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(buf.c_str(), &end, 10);
  if (errno != 0 || end != buf.c_str() + buf.size()) return false;
  out = v;
  return true;
}

bool parseDouble(std::string_view s, double& out) {
  s = trim(s);
  if (s.empty() || s.size() > 64) return false;
  const std::string buf(s);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(buf.c_str(), &end);
  if (errno == ERANGE || end != buf.c_str() + buf.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

}  // namespace wmrnav
