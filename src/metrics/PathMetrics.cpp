// Bench-MR path metrics (shared/maps/BENCHMR.md section 4), restated for std::vector<Pose2>.
#include "wmrnav/metrics/PathMetrics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

double dist(const Pose2& a, const Pose2& b) { return std::hypot(b.x - a.x, b.y - a.y); }

void requireFinite(const std::vector<Pose2>& path, const char* who) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!path[i].isFinite()) {
      std::ostringstream os;
      os << who << ": pose " << i << " of " << path.size() << " is not finite";
      throw InvalidArgument(os.str());
    }
  }
}

void requireSpacing(double spacing, const char* who) {
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw InvalidArgument(std::string(who) + ": curvature spacing must be positive and finite");
}

/// Curvature 1/R of the circle through a, b, c: 4 * area / (|ab| |bc| |ca|). Collinear points
/// give 0 here (Bench-MR's centre formula gives NaN for exactly horizontal triples; see
/// BENCHMR.md, normalized_curvature quirk).
double circleCurvature(const Pose2& a, const Pose2& b, const Pose2& c) {
  const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  const double denom = dist(a, b) * dist(b, c) * dist(a, c);
  if (cross == 0.0) return 0.0;
  return 2.0 * std::abs(cross) / denom;
}

/// Bench-MR's greedy non-overlapping triples; calls f(a, b, c) for each usable one.
template <typename F>
void forEachTriple(const std::vector<Pose2>& p, double spacing, F&& f) {
  const std::size_t n = p.size();
  std::size_t i = 0;
  while (i + 2 < n) {
    std::size_t j = i + 1;
    while (j < n && dist(p[i], p[j]) < spacing) ++j;
    if (j >= n) return;
    std::size_t k = j + 1;
    while (k < n && dist(p[j], p[k]) < spacing) ++k;
    if (k >= n) return;
    const bool repeated = (p[i].x == p[j].x && p[i].y == p[j].y) ||
                          (p[j].x == p[k].x && p[j].y == p[k].y) ||
                          (p[i].x == p[k].x && p[i].y == p[k].y);
    if (!repeated) f(p[i], p[j], p[k]);
    i = k + 1;
  }
}

/// Absolute heading changes at each interior vertex after dropping consecutive repeats; calls
/// f(index of p_cur in the input, delta).
template <typename F>
void forEachTurn(const std::vector<Pose2>& p, F&& f) {
  std::vector<std::size_t> idx;
  idx.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!idx.empty() && dist(p[idx.back()], p[i]) <= 0.0) continue;
    idx.push_back(i);
  }
  for (std::size_t m = 1; m + 1 < idx.size(); ++m) {
    const Pose2& a = p[idx[m - 1]];
    const Pose2& b = p[idx[m]];
    const Pose2& c = p[idx[m + 1]];
    const double h0 = std::atan2(b.y - a.y, b.x - a.x);
    const double h1 = std::atan2(c.y - b.y, c.x - b.x);
    f(idx[m], std::abs(angleDiff(h1, h0)));
  }
}

}  // namespace

std::vector<Pose2> interpolatePath(const std::vector<Pose2>& path, std::size_t count) {
  requireFinite(path, "interpolatePath");
  if (path.size() < 2 || count <= path.size()) return path;
  // Same allocation rule as OMPL's PathGeometric::interpolate(count).
  double remaining = pathLength(path);
  std::size_t left = count;  // states still to be emitted (including the last one)
  const std::size_t n1 = path.size() - 1;
  std::vector<Pose2> out;
  out.reserve(count);
  for (std::size_t i = 0; i < n1; ++i) {
    const Pose2& s1 = path[i];
    const Pose2& s2 = path[i + 1];
    out.push_back(s1);
    // Intermediate states this segment may take while leaving one per remaining vertex.
    const long maxNew =
        static_cast<long>(left) + static_cast<long>(i) - static_cast<long>(path.size());
    if (maxNew > 0) {
      const double seg = dist(s1, s2);
      long ns;
      if (i + 1 == n1) {
        ns = maxNew + 2;
      } else if (remaining > 0.0) {
        ns = static_cast<long>(std::floor(0.5 + static_cast<double>(left) * seg / remaining)) + 1;
      } else {
        ns = 0;  // zero-length remainder: OMPL would divide 0 by 0; put the states at the end
      }
      if (ns > 2) {
        ns = std::min(ns - 2, maxNew);
        for (long j = 1; j <= ns; ++j)
          out.push_back(interpolate(s1, s2, static_cast<double>(j) / static_cast<double>(ns + 1)));
      } else {
        ns = 0;
      }
      left -= static_cast<std::size_t>(ns + 1);
      remaining -= seg;
    } else {
      --left;
    }
  }
  out.push_back(path[n1]);
  return out;
}

double pathLength(const std::vector<Pose2>& path) {
  double L = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) L += dist(path[i - 1], path[i]);
  return L;
}

double maxCurvature(const std::vector<Pose2>& path, double spacing) {
  requireSpacing(spacing, "maxCurvature");
  if (path.empty()) return std::numeric_limits<double>::infinity();
  double best = 0.0;
  forEachTriple(path, spacing, [&](const Pose2& a, const Pose2& b, const Pose2& c) {
    best = std::max(best, circleCurvature(a, b, c));
  });
  return best;
}

double normalizedCurvature(const std::vector<Pose2>& path, double spacing, double cap) {
  requireSpacing(spacing, "normalizedCurvature");
  double sum = 0.0;
  forEachTriple(path, spacing, [&](const Pose2& a, const Pose2& b, const Pose2& c) {
    sum += std::min(circleCurvature(a, b, c), cap) * (dist(a, b) + dist(b, c));
  });
  return sum;
}

double angleOverLength(const std::vector<Pose2>& path) {
  const double L = pathLength(path);
  if (!(L > 0.0)) return 0.0;
  double total = 0.0;
  forEachTurn(path, [&](std::size_t, double d) { total += d; });
  return total / L;
}

std::vector<std::size_t> cuspIndices(const std::vector<Pose2>& path, double angle) {
  std::vector<std::size_t> out;
  forEachTurn(path, [&](std::size_t i, double d) {
    if (d > angle) out.push_back(i);
  });
  return out;
}

double smoothness(const std::vector<Pose2>& path) {
  // OMPL PathGeometric::smoothness(): squared turning angle per mean segment length.
  double s = 0.0;
  if (path.size() < 3) return s;
  double a = dist(path[0], path[1]);
  for (std::size_t i = 2; i < path.size(); ++i) {
    const double b = dist(path[i - 1], path[i]);
    const double c = dist(path[i - 2], path[i]);
    const double cosv = (a * a + b * b - c * c) / (2.0 * a * b);
    if (cosv > -1.0 && cosv < 1.0) {
      const double k = 2.0 * (kPi - std::acos(cosv)) / (a + b);
      s += k * k;
    }
    a = b;
  }
  return s;
}

PathMetrics computePathMetrics(const std::vector<Pose2>& path, const CollisionWorld* world,
                               const PathMetricsOptions& options) {
  requireFinite(path, "computePathMetrics");
  requireSpacing(options.curvatureSpacing, "computePathMetrics");
  if (std::isnan(options.curvatureCap) || !(options.curvatureCap >= 0.0))
    throw InvalidArgument("computePathMetrics: curvature cap must be >= 0");
  if (!(options.cuspAngle >= 0.0 && options.cuspAngle <= kPi))
    throw InvalidArgument("computePathMetrics: cusp angle must be in [0, pi]");

  const std::vector<Pose2> p =
      options.interpolateTo > 0 ? interpolatePath(path, options.interpolateTo) : path;
  PathMetrics m;
  m.states = p.size();
  m.length = pathLength(p);
  m.maxCurvature = maxCurvature(p, options.curvatureSpacing);
  m.normalizedCurvature = normalizedCurvature(p, options.curvatureSpacing, options.curvatureCap);
  m.aol = angleOverLength(p);
  m.cuspIndices = cuspIndices(p, options.cuspAngle);
  m.cusps = static_cast<int>(m.cuspIndices.size());
  m.smoothness = smoothness(p);
  if (world && !p.empty()) {
    std::vector<double> c;
    c.reserve(p.size());
    double sum = 0.0;
    for (const Pose2& s : p) {
      if (!world->isValid(s)) m.collides = true;
      c.push_back(world->clearance(s));
      sum += c.back();
    }
    m.meanClearance = sum / static_cast<double>(c.size());
    std::sort(c.begin(), c.end());
    m.minClearance = c.front();
    m.maxClearance = c.back();
    const std::size_t h = c.size() / 2;
    m.medianClearance = c.size() % 2 ? c[h] : 0.5 * (c[h - 1] + c[h]);
  }
  return m;
}

}  // namespace wmrnav
