// Private to the smoother: fitting one piece of the control polygon with a clamped B-spline and
// certifying it against the footprint (conservative advancement along the curve, local repair
// of colliding spans) — the job between vertex reduction (VertexReduction.h) and assembly of
// the stretches (BSplineSmoother.cpp). Included by BSplineSmoother.cpp only.
//
//  a. Control points = those vertices, plus one control point at headingDistance along the start
//     yaw (after the start) and one against the goal yaw (before the goal), so the clamped curve
//     leaves the start and reaches the goal with exactly those headings. Knots: clamped uniform
//     (eq. 26).
//  b. Verification, per knot span, continuous and of the returned poses as a consumer reads
//     them: CurveCertifier (collision/CurveCertifier.h). A span it rejects counts as colliding.
//     The planning bounds are covered by the convex hull property.
//  c. Repair by local control: the corner vertices whose control points govern a colliding
//     span get k - 1 extra control points on each adjacent leg, at distances shrinking by
//     repairShrink per round, which pulls that piece of the curve towards the polyline; start
//     and goal heading points move closer. Only spans whose control points or knots changed
//     are checked again. Up to maxRepairIterations rounds.
//  d. Fallback (counted in fallbackStretches): the path is split at the corner still blamed
//     and smoothed as separate clamped pieces that end / begin exactly at that vertex, joined
//     by a turn on the spot there (checked with motionInCollision). If that turn collides, or
//     an end point is blamed, the input path between the neighbouring vertices is spliced in
//     instead (the input's own motion: linear x, y, shortest-angle yaw, checked with
//     motionInCollision), with turns on the spot at both seams; a colliding seam widens the
//     stretch by one vertex. If the input itself collides where it is needed, the input is
//     returned with valid = false: the smoother never returns a path it has not proven free.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/collision/CurveCertifier.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/smoothing/BSplineSmoother.h"

namespace wmrnav::smoothing_detail {

using P = Eigen::Vector2d;

/// Shortcut chords keep at least this clearance [m] (the raw path's own segments need not):
/// a chord that merely grazes an obstacle makes the spline through it graze too, which is
/// slow to verify and leaves no room for the repair.
inline constexpr double kShortcutClearance = 0.02;
/// Curvature samples per span for SmoothingResult::maxCurvature.
inline constexpr int kCurvatureSamples = 32;

/// One control point and the vertex (index into the smoother's vertex list) whose repair
/// level produced it.
struct Ctrl {
  P p;
  int owner;
};

using SpanResult = CurveCertifier::Certificate;

struct PieceResult {
  bool ok = false;
  BSpline spline;
  std::vector<Pose2> samples;  ///< start to end, both included
  std::set<int> badOwners;     ///< owners of the spans still colliding (when !ok)
  int repairs = 0;
  int rounds = 0;
  std::size_t queries = 0;
};

class PieceFitter {
 public:
  /// flip = pi for a stretch driven backwards: the robot's yaw is the curve's tangent + flip.
  /// margin [m]: curve pieces and seam turns are certified with the footprint buffered by it.
  PieceFitter(const BSplineSmootherOptions& o, const CollisionWorld& w,
              const std::vector<Pose2>& raw, const std::vector<std::size_t>& verts, double flip,
              double margin)
      : o_(o),
        world_(w),
        raw_(raw),
        W_(verts),
        flip_(flip),
        margin_(margin),
        cert_(w, o.sampleStep, flip, margin) {
    for (std::size_t i : verts) X_.push_back(raw[i].position());
  }

  int lastVertex() const { return static_cast<int>(W_.size()) - 1; }

  /// Smooths vertices a..b as one clamped spline with repair rounds.
  PieceResult solvePiece(int a, int b) {
    PieceResult res;
    const bool sYaw = a == 0 && o_.honourStartYaw;
    const bool gYaw = b == lastVertex() && o_.honourGoalYaw;
    std::vector<int> level(static_cast<std::size_t>(b - a + 1), 0);
    std::map<std::vector<double>, SpanResult> cache;
    const int k = o_.order;
    for (int round = 0;; ++round) {
      const std::vector<Ctrl> cps = controlPoints(a, b, sYaw, gYaw, level);
      std::vector<P> pts;
      for (const Ctrl& c : cps) pts.push_back(c.p);
      BSpline s(k, pts);
      const std::vector<double>& t = s.knots();
      std::set<int> bad;
      std::vector<const SpanResult*> spans;
      const int n = static_cast<int>(pts.size()) - 1;
      for (int mu = k - 1; mu <= n; ++mu) {
        // The span's shape is fixed by its k control points and 2k - 2 local knots.
        std::vector<double> key;
        key.reserve(4 * k);
        for (int i = mu - k + 1; i <= mu; ++i) {
          key.push_back(pts[i].x());
          key.push_back(pts[i].y());
        }
        for (int i = mu - k + 2; i <= mu + k - 1; ++i) key.push_back(t[i] - t[mu]);
        auto it = cache.find(key);
        if (it == cache.end()) {
          it = cache.emplace(std::move(key), cert_.certifySpan(s, mu)).first;
          res.queries += it->second.queries;
        }
        spans.push_back(&it->second);
        if (!it->second.free) {
          // Blame the vertices that own the span's inner control points (the curve runs
          // nearest to those; for k = 3 the middle one), corners before the end points: a
          // corner is what cuts into obstacles, and blaming an end point would give away the
          // start / goal heading or, in a fallback, a whole leg.
          bool corner = false;
          for (int i = mu - k + 2; i <= mu - 1; ++i)
            corner = corner || (cps[i].owner > a && cps[i].owner < b);
          for (int i = mu - k + 2; i <= mu - 1; ++i)
            if (!corner || (cps[i].owner > a && cps[i].owner < b)) bad.insert(cps[i].owner);
        }
      }
      if (bad.empty()) {
        res.ok = true;
        for (const SpanResult* sp : spans)
          res.samples.insert(res.samples.end(), sp->samples.begin(), sp->samples.end());
        Pose2 end(X_[b].x(), X_[b].y(), wrapAngle(s.heading(s.tMax()) + flip_));
        if (gYaw) end.yaw = raw_[W_[b]].yaw;
        res.samples.push_back(end);
        res.samples.front().x = X_[a].x();  // exact start (the clamped curve's first point)
        res.samples.front().y = X_[a].y();
        if (sYaw) res.samples.front().yaw = raw_[W_[a]].yaw;
        res.spline = std::move(s);
        return res;
      }
      res.badOwners = bad;
      if (round >= o_.maxRepairIterations) return res;
      bool changed = false;
      for (int v : bad) {
        const bool canTighten = (v > a && v < b) || (v == a && sYaw) || (v == b && gYaw);
        int& L = level[static_cast<std::size_t>(v - a)];
        if (canTighten && L < o_.maxRepairIterations) {
          ++L;
          ++res.repairs;
          changed = true;
        }
      }
      if (!changed) return res;
      ++res.rounds;
    }
  }

  /// Input motion raw[i] -> raw[i + 1] is free (cached).
  bool rawSegmentFree(std::size_t i) {
    if (rawFree_.empty()) rawFree_.assign(raw_.size(), -1);
    if (rawFree_[i] < 0)
      rawFree_[i] = world_.isValid(raw_[i]) && world_.isValid(raw_[i + 1]) &&
                            !world_.motionInCollision(raw_[i], raw_[i + 1])
                        ? 1
                        : 0;
    return rawFree_[i] == 1;
  }

  /// A turn on the spot at position p from yaw h0 to h1 is free (keeps the margin).
  bool spotTurnFree(const P& p, double h0, double h1) const {
    if (h0 == h1) return true;
    const Pose2 a(p.x(), p.y(), h0), b(p.x(), p.y(), h1);
    if (margin_ <= 0.0) return !world_.motionInCollision(a, b);
    // Conservative advancement for the buffered footprint (its points move at most R per
    // radian, as the footprint's): clearance c beyond the margin certifies c / R further.
    const double R = world_.circumscribedRadius(), turn = std::abs(angleDiff(h1, h0));
    const double graze = CurveCertifier::kGrazeClearance;
    double t = 0.0;
    for (int steps = 0; steps < CollisionWorld::kMaxAdvanceSteps; ++steps) {
      const double c = world_.clearance(interpolate(a, b, t), margin_ + R * turn + graze) - margin_;
      if (c <= graze) return false;
      if (R * turn * (1.0 - t) < c) return true;
      t += c / (R * turn);
    }
    return false;
  }

  const std::vector<Pose2>& raw() const { return raw_; }
  const std::vector<std::size_t>& verts() const { return W_; }

 private:
  /// Control points of the piece a..b for the given repair levels (level index v - a).
  std::vector<Ctrl> controlPoints(int a, int b, bool sYaw, bool gYaw,
                                  const std::vector<int>& level) const {
    const int k = o_.order;
    std::vector<Ctrl> c;
    c.push_back({X_[a], a});
    if (sYaw) c.push_back({headingPoint(a, a + 1, raw_[W_[a]].yaw - flip_, level[0]), a});
    for (int v = a + 1; v < b; ++v) {
      const int L = level[static_cast<std::size_t>(v - a)];
      // Capped below half a leg so that neighbouring corners' points never meet or cross.
      const double f = std::min(0.45, std::pow(o_.repairShrink, L));
      if (L > 0)
        for (int j = k - 1; j >= 1; --j)
          c.push_back({X_[v] + (f * j / (k - 1)) * (X_[v - 1] - X_[v]), v});
      c.push_back({X_[v], v});
      if (L > 0)
        for (int j = 1; j <= k - 1; ++j)
          c.push_back({X_[v] + (f * j / (k - 1)) * (X_[v + 1] - X_[v]), v});
    }
    if (gYaw) {
      const double yaw = raw_[W_[b]].yaw - flip_ + kPi;  // placed behind the goal
      c.push_back({headingPoint(b, b - 1, yaw, level.back()), b});
    }
    c.push_back({X_[b], b});
    // Too few for the order (short straight pieces): split the longest control leg.
    while (static_cast<int>(c.size()) < k) {
      std::size_t best = 0;
      double bl = -1.0;
      for (std::size_t i = 0; i + 1 < c.size(); ++i) {
        const double l = (c[i + 1].p - c[i].p).norm();
        if (l > bl) bl = l, best = i;
      }
      c.insert(c.begin() + static_cast<long>(best) + 1,
               Ctrl{0.5 * (c[best].p + c[best + 1].p), c[best].owner});
    }
    return c;
  }

  /// Control point at distance d along yaw from vertex v (d capped at half the leg v - w and
  /// shrunk per repair level), pulled back inside the planning bounds.
  P headingPoint(int v, int w, double yaw, int level) const {
    double d = std::min(o_.headingDistance, 0.5 * (X_[w] - X_[v]).norm()) *
               std::pow(o_.repairShrink, level);
    const P dir(std::cos(yaw), std::sin(yaw));
    const Bounds& B = world_.bounds();
    const P& x = X_[v];
    // Largest d' <= d with x + d' dir inside the bounds (x itself is inside for a valid input).
    if (!B.empty() && B.contains(x.x(), x.y())) {
      if (dir.x() > 0) d = std::min(d, (B.xmax - x.x()) / dir.x());
      if (dir.x() < 0) d = std::min(d, (B.xmin - x.x()) / dir.x());
      if (dir.y() > 0) d = std::min(d, (B.ymax - x.y()) / dir.y());
      if (dir.y() < 0) d = std::min(d, (B.ymin - x.y()) / dir.y());
    }
    if (!(d > 1e-9)) d = 1e-9;  // keep the control points distinct
    return x + d * dir;
  }

  const BSplineSmootherOptions& o_;
  const CollisionWorld& world_;
  const std::vector<Pose2>& raw_;
  std::vector<std::size_t> W_;
  std::vector<P> X_;
  double flip_;
  double margin_;
  CurveCertifier cert_;
  std::vector<signed char> rawFree_;
};

}  // namespace wmrnav::smoothing_detail
