#include "wmrnav/control/ReferencePath.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "wmrnav/core/Error.h"

namespace wmrnav {

bool ReferencePath::reverses() const {
  return std::find(directions_.begin(), directions_.end(), kBackward) != directions_.end();
}

ReferencePath::ReferencePath(std::vector<Pose2> poses) {
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!poses[i].isFinite())
      throw InvalidArgument("ReferencePath: pose " + std::to_string(i) + " is not finite");
  poses_.reserve(poses.size());
  for (const Pose2& p : poses) {
    if (!poses_.empty() && std::hypot(p.x - poses_.back().x, p.y - poses_.back().y) < 1e-9) {
      poses_.back().yaw = p.yaw;
      continue;
    }
    poses_.push_back(Pose2(p.x, p.y, wrapAngle(p.yaw)));
  }
  if (poses_.size() < 2)
    throw InvalidArgument("ReferencePath: needs at least two distinct positions");
  directions_ = travelDirections(poses_);
  const std::size_t n = poses_.size();
  s_.assign(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    s_[i] = s_[i - 1] + std::hypot(poses_[i].x - poses_[i - 1].x, poses_[i].y - poses_[i - 1].y);
  kappa_.assign(n, 0.0);
  // Turning angle / mean adjacent length: second-order accurate on uniformly sampled curves and
  // independent of the sample yaws (which may be anything the caller chose).
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = std::atan2(poses_[i].y - poses_[i - 1].y, poses_[i].x - poses_[i - 1].x);
    const double h1 = std::atan2(poses_[i + 1].y - poses_[i].y, poses_[i + 1].x - poses_[i].x);
    kappa_[i] = angleDiff(h1, h0) / (0.5 * (s_[i + 1] - s_[i - 1]));
  }
  if (n > 2) {
    kappa_[0] = kappa_[1];
    kappa_[n - 1] = kappa_[n - 2];
  }
}

ReferencePath ReferencePath::fromPoints(const std::vector<Eigen::Vector2d>& pts, double finalYaw) {
  std::vector<Eigen::Vector2d> q;
  for (const auto& p : pts)
    if (q.empty() || (p - q.back()).norm() >= 1e-9) q.push_back(p);
  if (q.size() < 2) throw InvalidArgument("ReferencePath: needs at least two distinct positions");
  std::vector<Pose2> poses(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    const Eigen::Vector2d d = i == 0              ? q[1] - q[0]
                              : i + 1 == q.size() ? q[i] - q[i - 1]
                                                  : q[i + 1] - q[i - 1];
    poses[i] = Pose2(q[i].x(), q[i].y(), std::atan2(d.y(), d.x()));
  }
  if (std::isfinite(finalYaw)) poses.back().yaw = wrapAngle(finalYaw);
  ReferencePath path(std::move(poses));
  path.hasHeadings_ = false;
  return path;
}

std::size_t ReferencePath::segmentAt(double s) const {
  if (s <= 0.0) return 0;
  const auto it = std::upper_bound(s_.begin(), s_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - s_.begin());
  return std::min(i == 0 ? 0 : i - 1, s_.size() - 2);
}

Pose2 ReferencePath::sample(double s) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segmentAt(s);
  const double len = s_[i + 1] - s_[i];
  return interpolate(poses_[i], poses_[i + 1], len > 0.0 ? (s - s_[i]) / len : 0.0);
}

Pose2 ReferencePath::sampleExtended(double s) const {
  if (s > length()) {
    const Pose2& e = poses_.back();
    const double d = s - length();
    return Pose2(e.x + d * std::cos(e.yaw), e.y + d * std::sin(e.yaw), e.yaw);
  }
  if (s < 0.0) {
    const Pose2& b = poses_.front();
    return Pose2(b.x + s * std::cos(b.yaw), b.y + s * std::sin(b.yaw), b.yaw);
  }
  return sample(s);
}

double ReferencePath::curvature(double s) const {
  s = std::clamp(s, 0.0, length());
  const std::size_t i = segmentAt(s);
  const double len = s_[i + 1] - s_[i];
  const double t = len > 0.0 ? (s - s_[i]) / len : 0.0;
  return kappa_[i] + t * (kappa_[i + 1] - kappa_[i]);
}

double ReferencePath::maxAbsCurvature(double s0, double s1) const {
  if (s1 < s0) std::swap(s0, s1);
  double m = std::max(std::abs(curvature(s0)), std::abs(curvature(s1)));
  for (std::size_t i = segmentAt(s0) + 1; i < s_.size() && s_[i] <= s1; ++i)
    m = std::max(m, std::abs(kappa_[i]));
  return m;
}

ReferencePath::Projection ReferencePath::projectRange(const Eigen::Vector2d& p, std::size_t i0,
                                                      std::size_t i1) const {
  Projection best;
  double bestD2 = std::numeric_limits<double>::infinity();
  double bestT = 0.0;
  for (std::size_t i = i0; i <= i1; ++i) {
    const double ax = poses_[i].x, ay = poses_[i].y;
    const double dx = poses_[i + 1].x - ax, dy = poses_[i + 1].y - ay;
    const double len2 = dx * dx + dy * dy;
    double t = ((p.x() - ax) * dx + (p.y() - ay) * dy) / len2;
    t = std::clamp(t, 0.0, 1.0);
    const double fx = ax + t * dx - p.x(), fy = ay + t * dy - p.y();
    const double d2 = fx * fx + fy * fy;
    if (d2 < bestD2) {
      bestD2 = d2;
      bestT = t;
      best.segment = i;
    }
  }
  const std::size_t i = best.segment;
  const Pose2& a = poses_[i];
  const Pose2& b = poses_[i + 1];
  best.s = s_[i] + bestT * (s_[i + 1] - s_[i]);
  best.pose = interpolate(a, b, bestT);
  best.distance = std::sqrt(bestD2);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double cross = dx * (p.y() - best.pose.y) - dy * (p.x() - best.pose.x);
  best.lateral = cross >= 0.0 ? best.distance : -best.distance;
  best.curvature = kappa_[i] + bestT * (kappa_[i + 1] - kappa_[i]);
  return best;
}

ReferencePath::Projection ReferencePath::project(const Eigen::Vector2d& p) const {
  return projectRange(p, 0, s_.size() - 2);
}

ReferencePath::Projection ReferencePath::project(const Eigen::Vector2d& p, double hint,
                                                 double ahead, double back) const {
  const std::size_t i0 = segmentAt(hint - std::max(0.0, back));
  const std::size_t i1 = segmentAt(hint + std::max(0.0, ahead));
  return projectRange(p, i0, i1);
}

std::vector<GearLeg> splitAtCusps(const std::shared_ptr<const ReferencePath>& path) {
  if (!path) throw InvalidArgument("splitAtCusps: null path");
  if (!path->hasHeadings()) return {GearLeg{path, 1, 0.0}};
  const std::vector<Pose2>& p = path->poses();
  const std::size_t n = p.size();
  std::vector<int> gear(n - 1, 1);
  int last = 1;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double dx = p[i + 1].x - p[i].x, dy = p[i + 1].y - p[i].y;
    const double hx = std::cos(p[i].yaw) + std::cos(p[i + 1].yaw);
    const double hy = std::sin(p[i].yaw) + std::sin(p[i + 1].yaw);
    const double norm = std::hypot(dx, dy) * std::hypot(hx, hy);
    const double c = norm > 0.0 ? (dx * hx + dy * hy) / norm : 0.0;
    if (std::abs(c) >= 0.3) last = c > 0.0 ? 1 : -1;
    gear[i] = last;
  }
  // Breaks: every gear change, and the sharpest sample of each corner of a gear run. Directions
  // in and out of a sample are chords over kCornerArc of the same gear run, so a kink spread
  // over a few millimetres of samples is seen as one corner.
  auto dirTo = [&](std::size_t a, std::size_t b) {
    return std::atan2(p[b].y - p[a].y, p[b].x - p[a].x);
  };
  std::vector<std::size_t> breaks;          // sample indices that end a leg
  std::vector<double> inDir(n), outDir(n);  // chord directions at breaks
  std::size_t run = 0;                      // first segment of the current gear run
  for (std::size_t i = 1; i < n; ++i) {
    if (i + 1 < n && gear[i] == gear[run]) continue;
    // Gear run: segments run..i-1, samples run..i.
    double bestTurn = 0.0;
    std::size_t best = 0;
    for (std::size_t k = run + 1; k < i; ++k) {
      std::size_t b = k, f = k;
      while (b > run && path->arcLength(k) - path->arcLength(b) < kCornerArc) --b;
      while (f < i && path->arcLength(f) - path->arcLength(k) < kCornerArc) ++f;
      const double in = dirTo(b, k), out = dirTo(k, f);
      const double turn = std::abs(angleDiff(out, in));
      inDir[k] = in;
      outDir[k] = out;
      if (turn > kCornerAngle && turn > bestTurn) {
        bestTurn = turn;
        best = k;
      }
      const bool regionEnds = turn <= kCornerAngle || k + 1 == i;
      if (regionEnds && bestTurn > 0.0) {
        breaks.push_back(best);
        bestTurn = 0.0;
      }
    }
    if (i + 1 < n) {  // gear change at sample i
      breaks.push_back(i);
      inDir[i] = dirTo(i - 1, i);
      outDir[i] = dirTo(i, i + 1);
    }
    run = i;
  }
  std::vector<GearLeg> legs;
  // The last sample carries the goal yaw (the final alignment turns to it); when that is far
  // from the direction of travel (a rotation in place at the goal, merged into the last sample),
  // the last segment would twist the reference heading: the leg ends on its travel direction.
  const bool endTwisted = std::abs(angleDiff(p.back().yaw, dirTo(n - 2, n - 1))) > kCornerAngle;
  if (breaks.empty() && gear[0] == 1 && !endTwisted) {
    legs.push_back({path, 1, 0.0});
    return legs;
  }
  breaks.push_back(n - 1);
  std::size_t a = 0;
  for (std::size_t e : breaks) {
    // Next to a corner the leg follows the chord (the in/out direction) instead of the kink's
    // samples, whose curvature would otherwise feed forward into a hard turn at speed.
    const bool cornerA = a > 0 && gear[a - 1] == gear[a];
    const bool cornerE = e + 1 < n && gear[e - 1] == gear[e];
    std::vector<Pose2> q;
    for (std::size_t k = a; k <= e; ++k) {
      const bool inner = k != a && k != e &&
                         ((cornerA && path->arcLength(k) - path->arcLength(a) < kCornerArc) ||
                          (cornerE && path->arcLength(e) - path->arcLength(k) < kCornerArc));
      if (!inner) q.push_back(p[k]);
    }
    const int g = gear[a];
    if (g < 0)
      for (Pose2& x : q) x.yaw = wrapAngle(x.yaw + M_PI);
    // The end samples are shared with the neighbouring legs (and carry a merged rotation's
    // yaw): give them this leg's own direction of travel (the virtual heading).
    q.front().yaw = a == 0 ? dirTo(0, 1) : outDir[a];
    if (e + 1 < n)
      q.back().yaw = inDir[e];
    else if (endTwisted)
      q.back().yaw = dirTo(n - 2, n - 1);  // the virtual heading in either gear
    else if (g < 0)
      q.back().yaw = wrapAngle(p.back().yaw + M_PI);
    legs.push_back({std::make_shared<const ReferencePath>(std::move(q)), g, path->arcLength(a)});
    a = e;
  }
  return legs;
}

}  // namespace wmrnav
