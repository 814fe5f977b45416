// Private to the smoother: fitting one piece of the control polygon with a clamped B-spline and
// certifying it against the footprint (conservative advancement along the curve, local repair
// of colliding spans) — the job between vertex reduction (VertexReduction.h) and assembly of
// the stretches (BSplineSmoother.cpp). Included by BSplineSmoother.cpp only.
//
//  a. Control points = those vertices, plus one control point at headingDistance along the start
//     yaw (after the start) and one against the goal yaw (before the goal), so the clamped curve
//     leaves the start and reaches the goal with exactly those headings. Knots: clamped uniform
//     (eq. 26).
//  b. Verification, per knot span, continuous (no sampling gaps), and of the returned poses as
//     a consumer reads them (consecutive poses joined linearly in x, y and yaw): conservative
//     advancement along the curve. The pose is (P(t), tangent heading). From the derivative
//     control points (convex hull property) the span gives |P''| <= amax, |P'''| <= jmax and
//     |P'| >= vmin > 0 (distance from the origin to the hull of the first-derivative control
//     points), hence a turn-rate bound omega on [tc, tc + d] (|P''| / |P'| and
//     |P' x P''| / |P'|^2). Every footprint point then moves at most
//     D(d) = (|P'(tc)| + R omega) d + amax d^2 / 2 (R = circumscribed radius), along the curve
//     and along the chords between samples in that interval alike. One FCL clearance query c
//     at tc thus certifies everything up to D(d) = c; the output samples (<= sampleStep apart)
//     are placed so that every chord lies inside a certified interval (finer near obstacles).
//     Where that first-order step is short (the curve runs close beside an obstacle) a
//     second-order certificate is tried: over [tc, tc + H] every footprint vertex stays within
//     delta(H) = H^2 / 8 max |vertex acceleration| (+ the chords' sagitta R dtheta^2 / 8) of its
//     chord, so one CollisionWorld::sweptHullClearance(pose(tc), pose(tc + H)) > delta(H)
//     certifies the whole interval (a straight span in one query, however small its clearance).
//     A span collides (conservatively) when a clearance is <= 2 mm (kGrazeClearance: closer
//     passes would take thousands of steps per metre; the repair pulls them towards the input),
//     a probe ahead (taken when the clearance drops below 2 cm) is that close, vmin = 0
//     (possible cusp), or after 20000 samples. The planning bounds are covered by the convex
//     hull property: all control points of the span inside the bounds.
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
#include "wmrnav/core/Angle.h"
#include "wmrnav/smoothing/BSplineSmoother.h"

namespace wmrnav::smoothing_detail {

using P = Eigen::Vector2d;

/// Output samples may not turn by more than this between neighbours [rad]: keeps the dense
/// path readable for trackers and renderers even in tightly repaired corners.
inline constexpr double kMaxSampleTurn = 0.1;
/// Samples per span of a piece before it counts as grazing an obstacle (conservatively, as a
/// collision), like CollisionWorld::kMaxAdvanceSteps.
inline constexpr int kMaxSamplesPerSpan = 20000;
/// Clearance [m] at or below which the curve counts as touching (and gets repaired, which
/// pulls it back towards the input). Far above the collision world's contact epsilon on
/// purpose: advancement along or towards a tangential contact takes steps proportional to the
/// clearance (thousands of queries per metre at 1 mm), and a spline that passes a shelf 2 mm
/// away has cut the corner anyway. Conservative, never unsafe: the input itself is still
/// accepted down to the contact epsilon where a fallback needs it.
inline constexpr double kGrazeClearance = 2e-3;
/// Shortcut chords keep at least this clearance [m] (the raw path's own segments need not):
/// a chord that merely grazes an obstacle makes the spline through it graze too, which is
/// slow to verify and leaves no room for the repair.
inline constexpr double kShortcutClearance = 0.02;
/// Below this clearance [m] the verification probes ahead (see verifySpan) ...
inline constexpr double kProbeClearance = 0.02;
/// ... at this many times the certified step.
inline constexpr double kProbeFactor = 16.0;
/// Curvature samples per span for SmoothingResult::maxCurvature.
inline constexpr int kCurvatureSamples = 32;

inline double headingOf(const P& d) { return wrapAngle(std::atan2(d.y(), d.x())); }

/// Distance from the origin to the segment [a, b].
inline double originToSegment(const P& a, const P& b) {
  const P d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp(-a.dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d).norm();
}

/// Distance from the origin to the convex hull of pts (0 when the hull contains it). The hull
/// boundary is made of segments between the points, so outside the hull the minimum over all
/// pairs is exact; inside-ness is decided by the sign pattern of the hull's edges.
inline double originToHull(const std::vector<P>& pts) {
  if (pts.size() == 1) return pts[0].norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j)
      best = std::min(best, originToSegment(pts[i], pts[j]));
  if (best == 0.0 || pts.size() < 3) return best;
  // The origin is inside iff no point set lies entirely on one side of a line through the
  // origin, i.e. every direction from the origin has a point at angle < pi on both sides.
  std::vector<double> ang;
  for (const P& p : pts) ang.push_back(std::atan2(p.y(), p.x()));
  std::sort(ang.begin(), ang.end());
  double maxGap = ang.front() + 2.0 * kPi - ang.back();
  for (std::size_t i = 1; i < ang.size(); ++i) maxGap = std::max(maxGap, ang[i] - ang[i - 1]);
  return maxGap < kPi ? 0.0 : best;
}

/// One control point and the vertex (index into the smoother's vertex list) whose repair
/// level produced it.
struct Ctrl {
  P p;
  int owner;
};

/// A knot span's verification: whether the curve and the dense samples over it are free, and
/// the samples (from the span start, excluding its end).
struct SpanResult {
  bool free = false;
  std::vector<Pose2> samples;
  std::size_t queries = 0;
};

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
  PieceFitter(const BSplineSmootherOptions& o, const CollisionWorld& w,
              const std::vector<Pose2>& raw, const std::vector<std::size_t>& verts, double flip)
      : o_(o), world_(w), raw_(raw), W_(verts), R_(w.circumscribedRadius()), flip_(flip) {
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
          it = cache.emplace(std::move(key), verifySpan(s, mu)).first;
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

  /// A turn on the spot at position p from yaw h0 to h1 is free.
  bool spotTurnFree(const P& p, double h0, double h1) const {
    if (h0 == h1) return true;
    return !world_.motionInCollision(Pose2(p.x(), p.y(), h0), Pose2(p.x(), p.y(), h1));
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

  /// Samples span mu and proves the curve and the linear interpolation between the samples
  /// free, or finds it colliding. See BSplineSmoother.h, step 3.
  SpanResult verifySpan(const BSpline& s, int mu) const {
    SpanResult r;
    const int k = s.order();
    const std::vector<double>& t = s.knots();
    const std::vector<P>& cp = s.controlPoints();
    const Bounds& B = world_.bounds();
    for (int i = mu - k + 1; i <= mu; ++i)
      if (!B.contains(cp[i].x(), cp[i].y())) return r;  // convex hull may leave the bounds
    // Hull bounds over the span from the derivative control points (de Boor's formula):
    // P' = sum Q_i B_i, P'' = sum A_j C_j with convex weights, so |P''| <= amax,
    // |P' x P''| <= max |Q_i x A_j| and |P'| >= vmin (distance from the origin to hull(Q)).
    std::vector<P> Q, A;
    for (int i = mu - k + 1; i <= mu - 1; ++i)
      Q.push_back((k - 1) * (cp[i + 1] - cp[i]) / (t[i + k] - t[i + 1]));
    for (int j = 0; j + 1 < static_cast<int>(Q.size()); ++j) {
      const int i = mu - k + 1 + j;
      A.push_back((k - 2) * (Q[j + 1] - Q[j]) / (t[i + k] - t[i + 2]));
    }
    // Third derivative (k >= 4) for the local turn-rate bound below.
    std::vector<P> J;
    for (int j = 0; j + 1 < static_cast<int>(A.size()); ++j) {
      const int i = mu - k + 1 + j;
      J.push_back((k - 3) * (A[j + 1] - A[j]) / (t[i + k] - t[i + 3]));
    }
    double vmax = 0.0, amax = 0.0, xmax = 0.0, jmax = 0.0;
    for (const P& q : Q) vmax = std::max(vmax, q.norm());
    for (const P& a : A) amax = std::max(amax, a.norm());
    for (const P& j : J) jmax = std::max(jmax, j.norm());
    for (const P& q : Q)
      for (const P& a : A) xmax = std::max(xmax, std::abs(q.x() * a.y() - q.y() * a.x()));
    const double vmin = originToHull(Q);
    if (!(vmin > 1e-12 * std::max(1.0, vmax))) return r;  // possible cusp: heading undefined
    // |d heading / dt| = |P' x P''| / |P'|^2 <= |P''| / |P'|: span-wide bound (the tighter of
    // two), and a local one on [tc, tc + d] from |P'| >= v - amax d, |P''| <= a + jmax d.
    const double omegaSpan = std::min(amax / vmin, xmax / (vmin * vmin));
    auto omegaLocal = [&](double v, double a, double d) {
      const double lo = v - amax * d;
      return lo > 0.0 ? std::min(omegaSpan, (a + jmax * d) / lo) : omegaSpan;
    };
    // Second-order bound for sweptHullClearance: over [tc, tc + H] every footprint vertex
    // w = P + Rot(theta) p (|p| <= R) has |w''| <= |P''| + R (|theta''| + theta'^2), with
    // theta'' = P' x P''' / |P'|^2 - 2 (P' x P'')(P' . P'') / |P'|^4 (span-wide with
    // |P' x P''| <= xmax, zero on straight spans; locally with |P' x P''| <= |P'||P''|), so it
    // stays within H^2 / 8 max |w''| of its chord; a chord between output samples (yaw linear) adds
    // the sagitta R dtheta^2 / 8. Local bounds from |P'| >= v - amax H, |P''| <= a + jmax H.
    const double thetaDDSpan = jmax / vmin + 2.0 * xmax * amax / (vmin * vmin * vmin);
    auto hullDeviation = [&](double v, double a, double H) {
      const double vloc = v - amax * H;
      const double aloc = std::min(amax, a + jmax * H);
      double w = omegaSpan, tdd = thetaDDSpan;
      if (vloc > 0.0) {
        w = std::min(omegaSpan, aloc / vloc);
        tdd = std::min(thetaDDSpan, jmax / vloc + 2.0 * aloc * aloc /
                                                      (vloc * vloc));  // |P' x P''| <= |P'| |P''|
      }
      const double turn = std::min(kPi, w * H);
      return H * H * (aloc + R_ * (tdd + w * w)) / 8.0 + R_ * turn * turn / 8.0;
    };
    const double t0 = t[mu], t1 = t[mu + 1];
    // From tc, footprint points move at most D(d) = (|P'(tc)| + R omega) d + amax d^2 / 2 up to
    // tc + d (|P'| grows by at most amax per unit of t); Dinv solves D(d) = c.
    auto Dinv = [&](double b, double c) {
      return 2.0 * c / (b + std::sqrt(b * b + 2.0 * amax * c));
    };
    const double eps = CollisionWorld::kContactEpsilon;
    double certified = t0;  // curve and chords certified free up to here
    bool haveCert = false;
    double omegaNow = omegaSpan;  // turn-rate estimate for the sample spacing
    double tc = t0;
    for (int steps = 0; tc < t1; ++steps) {
      if (steps >= kMaxSamplesPerSpan) return r;
      const P pos = s.evaluate(tc);
      const P d1 = s.derivative(tc, 1);
      const Pose2 pose(pos.x(), pos.y(), wrapAngle(headingOf(d1) + flip_));
      r.samples.push_back(pose);
      const double v = d1.norm();
      // Next sample: spacing <= sampleStep (same bound with R = 0) and turn ~<= kMaxSampleTurn.
      double dt = Dinv(v, o_.sampleStep * (1.0 - 1e-5));  // margin for the end snap
      if (omegaNow > 0.0) dt = std::min(dt, kMaxSampleTurn / omegaNow);
      double tn = std::min(tc + dt, t1);
      // No sliver segments at the span end (rounding): a near-zero motion would duplicate the
      // next span's first sample.
      if (t1 - tn < 1e-6 * dt) tn = t1;
      // Every footprint point of the chord between the samples at tc and tn (x, y linear, yaw
      // linear), and of the curve in between, stays within D(tn - tq) of the footprint at the
      // last query tq (bounds integrated over [tq, tn]).
      if (!haveCert || tn >= certified) {
        const double left = t1 - tc;
        const double bSpan = v + R_ * omegaSpan;
        const double need = bSpan * left + 0.5 * amax * left * left;
        // (Bounded below: near the span end `need` gets tiny, and a capped answer must not
        // read as grazing.)
        const double c =
            world_.clearance(pose, std::max(need * (1.0 + 1e-9) + 1e-9, 2.0 * kGrazeClearance));
        ++r.queries;
        if (c <= kGrazeClearance) {
          r.samples.clear();
          return r;
        }
        const double a = s.derivative(tc, 2).norm();
        if (c > need) {
          certified = std::numeric_limits<double>::infinity();
        } else {
          // Certified step: the span-wide bound is always valid; the local one is tried by
          // fixed-point iteration and kept once it validates itself (d <= Dinv(omega(d))).
          double best = Dinv(bSpan, c);
          double d = Dinv(v + R_ * omegaLocal(v, a, 0.0), c);
          for (int it = 0; it < 4 && d > best; ++it) {
            const double dd = Dinv(v + R_ * omegaLocal(v, a, d), c);
            if (d <= dd) {
              best = d;
              break;
            }
            d = dd;
          }
          certified = tc + best;
          omegaNow = omegaLocal(v, a, best);
        }
        haveCert = true;
        bool hullOk = false;
        // Second order: the first-order step above is about the clearance, which vanishes
        // where the curve runs close beside an obstacle. The hull of the footprints at tc and
        // tc + H, widened by the vertices' deviation from their chords (O(H^2)), certifies
        // [tc, tc + H] in one query however small the clearance, as long as the hull keeps
        // more than that deviation away from the obstacles (see hullDeviation).
        if (certified < t1) {
          const double firstOrder = certified - tc;
          const double target = 0.5 * c;
          double H = left;
          // The hull of two rotated footprints also bulges beyond the swept area by up to
          // ~R dtheta / 2 (long edges crossing): aim below that too, or the query is wasted.
          auto guess = [&](double h) {
            return hullDeviation(v, a, h) + 0.5 * R_ * omegaLocal(v, a, h) * h;
          };
          while (H > firstOrder && guess(H) > target) H *= 0.5;
          for (int attempt = 0; attempt < 2 && H > 2.0 * firstOrder; ++attempt, H *= 0.25) {
            const double dev = hullDeviation(v, a, H);
            const double te = tc + H >= t1 ? t1 : tc + H;
            const P pe = s.evaluate(te);
            const Pose2 end(pe.x(), pe.y(), wrapAngle(headingOf(s.derivative(te, 1)) + flip_));
            ++r.queries;
            if (world_.sweptHullClearance(pose, end, dev * (1.0 + 1e-6) + 2.0 * eps) > dev + eps) {
              certified = te;
              omegaNow = omegaLocal(v, a, H);
              hullOk = true;
              break;
            }
          }
        }
        // Advancement towards a contact at a shallow angle converges slowly; a probe further
        // ahead ends it at once when the curve really runs into the obstacle.
        if (c < kProbeClearance && !hullOk) {
          const double tp = std::min(t1, tc + kProbeFactor * (certified - tc));
          const P pp = s.evaluate(tp);
          ++r.queries;
          const Pose2 probe(pp.x(), pp.y(), wrapAngle(headingOf(s.derivative(tp, 1)) + flip_));
          if (world_.clearance(probe, 2.0 * kGrazeClearance) <= kGrazeClearance) {
            r.samples.clear();
            return r;
          }
        }
        if (tn >= certified) tn = tc + 0.9 * (certified - tc);  // refine near obstacles
      }
      tc = tn;
    }
    r.free = true;
    return r;
  }

  const BSplineSmootherOptions& o_;
  const CollisionWorld& world_;
  const std::vector<Pose2>& raw_;
  std::vector<std::size_t> W_;
  std::vector<P> X_;
  double R_;
  double flip_;
  std::vector<signed char> rawFree_;
};

}  // namespace wmrnav::smoothing_detail
