// B-spline smoother: control points from the polyline, continuous footprint verification by
// conservative advancement along the curve, local repair, and splicing of the input where
// nothing else verifies. See BSplineSmoother.h for the pipeline.
#include "wmrnav/smoothing/BSplineSmoother.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

using P = Eigen::Vector2d;

/// Output samples may not turn by more than this between neighbours [rad]: keeps the dense
/// path readable for trackers and renderers even in tightly repaired corners.
constexpr double kMaxSampleTurn = 0.1;
/// Samples per span of a piece before it counts as grazing an obstacle (conservatively, as a
/// collision), like CollisionWorld::kMaxAdvanceSteps.
constexpr int kMaxSamplesPerSpan = 20000;
/// Clearance [m] at or below which the curve counts as touching (and gets repaired, which
/// pulls it back towards the input). Far above the collision world's contact epsilon on
/// purpose: advancement along or towards a tangential contact takes steps proportional to the
/// clearance (thousands of queries per metre at 1 mm), and a spline that passes a shelf 2 mm
/// away has cut the corner anyway. Conservative, never unsafe: the input itself is still
/// accepted down to the contact epsilon where a fallback needs it.
constexpr double kGrazeClearance = 2e-3;
/// Shortcut chords keep at least this clearance [m] (the raw path's own segments need not):
/// a chord that merely grazes an obstacle makes the spline through it graze too, which is
/// slow to verify and leaves no room for the repair.
constexpr double kShortcutClearance = 0.02;
/// Below this clearance [m] the verification probes ahead (see verifySpan) ...
constexpr double kProbeClearance = 0.02;
/// ... at this many times the certified step.
constexpr double kProbeFactor = 16.0;
/// A translation counts as driven along (or against) the yaw when both ends' yaw is within this
/// [rad] of its direction (or the opposite): a chord of an arc differs by half its turn.
constexpr double kGearTolerance = 0.35;
/// Curvature samples per span for SmoothingResult::maxCurvature.
constexpr int kCurvatureSamples = 32;

double headingOf(const P& d) { return wrapAngle(std::atan2(d.y(), d.x())); }

/// Distance from the origin to the segment [a, b].
double originToSegment(const P& a, const P& b) {
  const P d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp(-a.dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d).norm();
}

/// Distance from the origin to the convex hull of pts (0 when the hull contains it). The hull
/// boundary is made of segments between the points, so outside the hull the minimum over all
/// pairs is exact; inside-ness is decided by the sign pattern of the hull's edges.
double originToHull(const std::vector<P>& pts) {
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

class Engine {
 public:
  /// flip = pi for a stretch driven backwards: the robot's yaw is the curve's tangent + flip.
  Engine(const BSplineSmootherOptions& o, const CollisionWorld& w, const std::vector<Pose2>& raw,
         const std::vector<std::size_t>& verts, double flip)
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

void validateOptions(const BSplineSmootherOptions& o) {
  auto bad = [](const std::string& what) { throw InvalidArgument("BSplineSmoother: " + what); };
  if (o.order < 3 || o.order > BSpline::kMaxOrder)
    bad("order " + std::to_string(o.order) + " outside [3, " + std::to_string(BSpline::kMaxOrder) +
        "]");
  if (!(o.collinearTolerance >= 0.0) || !std::isfinite(o.collinearTolerance))
    bad("collinearTolerance must be finite and >= 0");
  if (!(o.headingDistance > 0.0) || !std::isfinite(o.headingDistance))
    bad("headingDistance must be finite and > 0");
  if (!(o.sampleStep > 0.0) || !(o.sampleStep <= 0.05)) bad("sampleStep must be in (0, 0.05]");
  if (o.maxRepairIterations < 0) bad("maxRepairIterations must be >= 0");
  if (!(o.endTurnThreshold >= 0.0)) bad("endTurnThreshold must be >= 0 (infinity = never)");
  if (!(o.repairShrink > 0.0 && o.repairShrink < 1.0)) bad("repairShrink must be in (0, 1)");
  if (!(o.curvatureLimit > 0.0)) bad("curvatureLimit must be > 0 (infinity = none)");
}

/// Fallback stretch of vertex indices [lo, hi]: lo == hi is a turn on the spot at that vertex,
/// otherwise the input path between the two vertices.
struct Interval {
  int lo, hi;
};

void addInterval(std::vector<Interval>& iv, Interval n) {
  iv.push_back(n);
  std::sort(iv.begin(), iv.end(), [](const Interval& x, const Interval& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  });
  std::vector<Interval> m;
  for (const Interval& x : iv) {
    if (!m.empty() && x.lo <= m.back().hi)  // overlapping or sharing a vertex
      m.back().hi = std::max(m.back().hi, x.hi);
    else
      m.push_back(x);
  }
  iv.swap(m);
}

double pathLen(const std::vector<Pose2>& p) {
  double L = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i)
    L += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return L;
}

}  // namespace

BSplineSmoother::BSplineSmoother(BSplineSmootherOptions options) : options_(options) {
  validateOptions(options_);
}

std::vector<std::size_t> BSplineSmoother::removeCollinear(const std::vector<Pose2>& raw,
                                                          double tolerance) {
  std::vector<std::size_t> idx;  // consecutive duplicates dropped
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (!idx.empty() && raw[idx.back()].x == raw[i].x && raw[idx.back()].y == raw[i].y) {
      if (i + 1 == raw.size()) idx.back() = i;  // keep the goal's own pose
      continue;
    }
    idx.push_back(i);
  }
  if (idx.size() <= 2) return idx;
  // One pass (A* paths have long runs): from the anchor, each vertex m passed over confines the
  // chord's direction to within asin(tol / d_m) of its own, so that m stays within tol of the
  // chord line; a later vertex ends the run when its direction leaves the intersection of
  // those cones, or when it is not beyond all of them (then the projection could fall off the
  // chord's end, e.g. a reversal).
  std::vector<std::size_t> keep = {idx[0]};
  std::size_t anchor = 0;  // position in idx
  double ref = 0.0, lo = 0.0, hi = 0.0, reach = 0.0;
  auto startRun = [&](std::size_t a) {
    anchor = a;
    const P d = raw[idx[a + 1]].position() - raw[idx[a]].position();
    ref = std::atan2(d.y(), d.x());
    lo = -kPi / 2;
    hi = kPi / 2;
    reach = 0.0;
  };
  auto cone = [&](std::size_t m, double& ang, double& dist) {
    const P d = raw[idx[m]].position() - raw[idx[anchor]].position();
    dist = d.norm();
    ang = angleDiff(std::atan2(d.y(), d.x()), ref);
  };
  startRun(0);
  for (std::size_t j = anchor + 1; j < idx.size(); ++j) {
    double ang, dist;
    cone(j, ang, dist);
    if (j > anchor + 1 && !(ang >= lo && ang <= hi && dist >= reach)) {
      keep.push_back(idx[j - 1]);
      startRun(j - 1);
      cone(j, ang, dist);  // j is the new run's first vertex
    }
    const double half = tolerance >= dist ? kPi / 2 : std::asin(tolerance / dist);
    lo = std::max(lo, ang - half);
    hi = std::min(hi, ang + half);
    reach = std::max(reach, dist);
  }
  keep.push_back(idx.back());
  return keep;
}

namespace {

/// One stretch driven in a single direction (flip = pi: backwards): vertices, shortcut, pieces
/// with repair, fallbacks, assembly. Sets everything but length, time and curvature.
SmoothingResult smoothStretch(const BSplineSmootherOptions& options, const std::vector<Pose2>& raw,
                              const CollisionWorld& world, double flip) {
  SmoothingResult out;
  std::vector<std::size_t> verts =
      BSplineSmoother::removeCollinear(raw, options.collinearTolerance);
  if (verts.size() < 2) {
    out.path = raw;
    out.valid = true;
    for (const Pose2& p : raw) out.valid = out.valid && world.isValid(p);
    for (std::size_t i = 0; out.valid && i + 1 < raw.size(); ++i)
      out.valid = !world.motionInCollision(raw[i], raw[i + 1]);
    return out;
  }
  if (options.shortcut && verts.size() > 2) {
    // Greedy: from each kept vertex, the farthest later one reachable by a straight
    // translation along the chord's heading.
    auto free = [&](std::size_t i, std::size_t j) {
      const double h = wrapAngle(std::atan2(raw[j].y - raw[i].y, raw[j].x - raw[i].x) + flip);
      const Pose2 a(raw[i].x, raw[i].y, h), b(raw[j].x, raw[j].y, h);
      return world.isValid(a) && world.isValid(b) &&
             world.sweptHullClearance(a, b, kShortcutClearance) >= kShortcutClearance;
    };
    std::vector<std::size_t> sc = {verts[0]};
    std::size_t i = 0;
    while (i + 1 < verts.size()) {
      std::size_t j = i + 1;
      while (j + 1 < verts.size() && free(verts[i], verts[j + 1])) ++j;
      sc.push_back(verts[j]);
      i = j;
    }
    verts.swap(sc);
  }
  out.vertices = verts.size();

  Engine eng(options, world, raw, verts, flip);
  const int m = eng.lastVertex();
  std::vector<Interval> intervals;
  std::map<std::pair<int, int>, PieceResult> pieces;  // solved pieces by vertex range
  auto invalidInput = [&]() {
    out = SmoothingResult{};
    out.path = raw;
    out.valid = false;
    out.vertices = verts.size();
    return out;
  };

  for (;;) {
    // Pieces are the gaps between the fallback intervals.
    std::vector<std::pair<int, int>> ranges;
    int cur = 0;
    for (const Interval& iv : intervals) {
      if (iv.lo > cur) ranges.emplace_back(cur, iv.lo);
      cur = iv.hi;
    }
    if (cur < m) ranges.emplace_back(cur, m);
    bool changed = false;
    for (const auto& r : ranges) {
      auto it = pieces.find(r);
      if (it == pieces.end()) it = pieces.emplace(r, eng.solvePiece(r.first, r.second)).first;
      const PieceResult& pr = it->second;
      if (pr.ok) continue;
      for (int v : pr.badOwners) {
        if (v == r.first)
          addInterval(intervals, {v, std::min(v + 1, r.second)});
        else if (v == r.second)
          addInterval(intervals, {std::max(v - 1, r.first), v});
        else
          addInterval(intervals, {v, v});
      }
      changed = true;
    }
    if (changed) continue;
    // All pieces verified: check the fallback stretches and their seams.
    auto pieceEndYaw = [&](int b) {  // heading at which the piece ending at vertex b arrives
      for (const auto& r : ranges)
        if (r.second == b) return pieces.at(r).samples.back().yaw;
      return 0.0;
    };
    auto pieceStartYaw = [&](int a) {
      for (const auto& r : ranges)
        if (r.first == a) return pieces.at(r).samples.front().yaw;
      return 0.0;
    };
    const auto& W = eng.verts();
    for (const Interval& iv : intervals) {
      if (iv.lo == iv.hi) {
        const Eigen::Vector2d p = raw[W[iv.lo]].position();
        if (!eng.spotTurnFree(p, pieceEndYaw(iv.lo), pieceStartYaw(iv.hi))) {
          addInterval(intervals, {iv.lo - 1, iv.hi + 1});  // interior vertex: both exist
          changed = true;
          break;
        }
        continue;
      }
      for (std::size_t i = W[iv.lo]; i < W[iv.hi]; ++i)
        if (!eng.rawSegmentFree(i)) return invalidInput();
      if (iv.lo > 0 &&
          !eng.spotTurnFree(raw[W[iv.lo]].position(), pieceEndYaw(iv.lo), raw[W[iv.lo]].yaw)) {
        addInterval(intervals, {iv.lo - 1, iv.hi});
        changed = true;
        break;
      }
      if (iv.hi < m &&
          !eng.spotTurnFree(raw[W[iv.hi]].position(), raw[W[iv.hi]].yaw, pieceStartYaw(iv.hi))) {
        addInterval(intervals, {iv.lo, iv.hi + 1});
        changed = true;
        break;
      }
    }
    if (changed) continue;

    // Assemble: pieces and stretches in order.
    std::size_t ii = 0, ri = 0;
    int at = 0;
    auto appendPoses = [&](const std::vector<Pose2>& v) {
      out.path.insert(out.path.end(), v.begin(), v.end());
    };
    auto samePose = [](const Pose2& a, const Pose2& b) {
      return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
    };
    while (at < m || (ii < intervals.size() && intervals[ii].lo == at)) {
      if (ii < intervals.size() && intervals[ii].lo == at) {
        const Interval& iv = intervals[ii++];
        if (iv.lo < iv.hi) {
          ++out.fallbackStretches;
          for (std::size_t i = W[iv.lo]; i < W[iv.hi]; ++i) {
            const Pose2 &a = raw[i], &b = raw[i + 1];
            const double L = std::hypot(b.x - a.x, b.y - a.y);
            const int n = std::max(1, static_cast<int>(std::ceil(L / options.sampleStep)));
            for (int j = 0; j < n; ++j) out.path.push_back(interpolate(a, b, double(j) / n));
          }
          // The stretch's last input pose; a following piece starts with a turn on the spot.
          out.path.push_back(raw[W[iv.hi]]);
        } else {
          ++out.fallbackStretches;  // a turn on the spot: the pieces' end poses meet here
        }
        at = iv.hi;
        if (at >= m) break;
        continue;
      }
      const auto& r = ranges[ri++];
      const PieceResult& pr = pieces.at(r);
      appendPoses(pr.samples);
      out.pieces.push_back(pr.spline);
      at = r.second;
    }
    // Seams where nothing turns leave identical neighbours; drop them.
    out.path.erase(std::unique(out.path.begin(), out.path.end(), samePose), out.path.end());
    for (const auto& kv : pieces) {
      out.repairs += kv.second.repairs;
      out.repairRounds += kv.second.rounds;
      out.clearanceQueries += kv.second.queries;
    }
    break;
  }
  out.valid = true;
  return out;
}

/// Direction of travel of each input motion raw[i] -> raw[i + 1]: +1 forwards (displacement
/// along the yaw), -1 backwards, 0 a turn on the spot. Only for inputs that drive along their
/// yaw, i.e. every translation within kGearTolerance of the yaw or its opposite at both ends
/// (lattice planners with reversing, Reeds-Shepp and control-based paths). Geometric SE2
/// planners interpolate the yaw independently of the motion (sideways driving): for them the
/// yaw says nothing about the direction of travel, so everything counts as forwards and only
/// the start and goal yaw are used (as for a path of positions).
std::vector<int> gears(const std::vector<Pose2>& raw) {
  std::vector<int> g(raw.size() > 0 ? raw.size() - 1 : 0, 0);
  bool consistent = true;
  for (std::size_t i = 0; i + 1 < raw.size(); ++i) {
    const double dx = raw[i + 1].x - raw[i].x, dy = raw[i + 1].y - raw[i].y;
    if (dx == 0.0 && dy == 0.0) continue;
    const double dir = std::atan2(dy, dx);
    const double d0 = std::abs(angleDiff(dir, raw[i].yaw)),
                 d1 = std::abs(angleDiff(dir, raw[i + 1].yaw));
    if (std::max(d0, d1) <= kGearTolerance) {
      g[i] = 1;
    } else if (std::min(d0, d1) >= kPi - kGearTolerance) {
      g[i] = -1;
    } else {
      consistent = false;
      break;
    }
  }
  if (!consistent)
    for (std::size_t i = 0; i + 1 < raw.size(); ++i)
      g[i] = raw[i + 1].x == raw[i].x && raw[i + 1].y == raw[i].y ? 0 : 1;
  return g;
}

}  // namespace

SmoothingResult BSplineSmoother::smooth(const std::vector<Pose2>& raw,
                                        const CollisionWorld& world) const {
  const auto tStart = std::chrono::steady_clock::now();
  if (raw.empty()) throw InvalidArgument("BSplineSmoother::smooth: empty path");
  for (std::size_t i = 0; i < raw.size(); ++i)
    if (!raw[i].isFinite())
      throw InvalidArgument("BSplineSmoother::smooth: pose " + std::to_string(i) + " of " +
                            std::to_string(raw.size()) + " is not finite");
  // Split at cusps (changes of the direction of travel): each stretch is smoothed on its own,
  // backwards ones with the robot's yaw = tangent + pi, and they meet at the cusp, where the
  // robot stops (and turns on the spot if the input does; that turn is the input's own).
  const std::vector<int> g = gears(raw);
  struct Stretch {
    std::size_t lo, hi;  // raw indices, inclusive
    int gear;            // +1 / -1, or 0 for a turn on the spot between stretches
  };
  std::vector<Stretch> stretches;
  {
    std::size_t lo = 0;
    int cur = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (g[i] == 0 || g[i] == cur) continue;
      if (cur == 0) {
        cur = g[i];
        continue;
      }
      // Cusp at raw[i]'s position: the previous stretch ends at the first pose there.
      std::size_t e = i;
      while (e > lo && g[e - 1] == 0) --e;
      stretches.push_back({lo, e, cur});
      if (e < i) stretches.push_back({e, i, 0});
      lo = i;
      cur = g[i];
    }
    stretches.push_back({lo, raw.size() - 1, cur >= 0 ? 1 : -1});
    // A large turn on the spot at the very start or end of the input stays one: honouring the
    // start / goal yaw with the curve instead would swing out (a loop as long as the turn is
    // wide, too much on a short path, e.g. out of one parking bay into the next).
    auto samePos = [&](std::size_t i, std::size_t j) {
      return raw[i].x == raw[j].x && raw[i].y == raw[j].y;
    };
    auto big = [&](std::size_t i, std::size_t j) {
      return std::abs(angleDiff(raw[j].yaw, raw[i].yaw)) > options_.endTurnThreshold;
    };
    Stretch& first = stretches.front();
    std::size_t j = first.lo;
    while (j < first.hi && samePos(j + 1, first.lo)) ++j;
    if (j > first.lo && j < first.hi && big(first.lo, j)) {
      const Stretch turn{first.lo, j, 0};
      first.lo = j;
      stretches.insert(stretches.begin(), turn);
    }
    Stretch& last = stretches.back();
    std::size_t e = last.hi;
    while (e > last.lo && samePos(e - 1, last.hi)) --e;
    if (last.gear != 0 && e < last.hi && e > last.lo && big(e, last.hi)) {
      const Stretch turn{e, last.hi, 0};
      last.hi = e;
      stretches.push_back(turn);
    }
  }
  SmoothingResult out;
  if (stretches.size() == 1) {
    out = smoothStretch(options_, raw, world, stretches[0].gear < 0 ? kPi : 0.0);
    out.pieceDirections.assign(out.pieces.size(), stretches[0].gear);
    out.gearStretches = out.valid ? 1 : 0;
    out.reverseStretches = stretches[0].gear < 0 ? 1 : 0;
  } else {
    out.valid = true;
    for (const Stretch& st : stretches) {
      const std::vector<Pose2> sub(raw.begin() + static_cast<long>(st.lo),
                                   raw.begin() + static_cast<long>(st.hi) + 1);
      SmoothingResult r;
      if (st.gear == 0) {  // the input's turn on the spot at a cusp
        r.path = sub;
        r.valid = true;
        for (std::size_t i = 0; r.valid && i + 1 < sub.size(); ++i)
          r.valid = !world.motionInCollision(sub[i], sub[i + 1]);
      } else {
        r = smoothStretch(options_, sub, world, st.gear < 0 ? kPi : 0.0);
        ++out.gearStretches;
        if (st.gear < 0) ++out.reverseStretches;
      }
      if (!r.valid) {  // the input collides where it is needed: return it, as for one stretch
        out = SmoothingResult{};
        out.path = raw;
        out.vertices = removeCollinear(raw, options_.collinearTolerance).size();
        out.length = pathLen(out.path);
        out.timeSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - tStart).count();
        return out;
      }
      const bool joint = !out.path.empty() && out.path.back().x == r.path.front().x &&
                         out.path.back().y == r.path.front().y &&
                         out.path.back().yaw == r.path.front().yaw;
      out.path.insert(out.path.end(), r.path.begin() + (joint ? 1 : 0), r.path.end());
      out.pieces.insert(out.pieces.end(), r.pieces.begin(), r.pieces.end());
      out.pieceDirections.insert(out.pieceDirections.end(), r.pieces.size(), st.gear);
      out.repairs += r.repairs;
      out.repairRounds += r.repairRounds;
      out.fallbackStretches += r.fallbackStretches;
      out.vertices += r.vertices;
      out.clearanceQueries += r.clearanceQueries;
    }
  }
  if (out.valid && out.pieces.size() == 1 && out.fallbackStretches == 0)
    out.spline = out.pieces.front();
  for (const BSpline& s : out.pieces) {
    for (int mu : s.spans()) {
      const double a = s.knots()[mu], b = s.knots()[mu + 1];
      for (int j = 0; j <= kCurvatureSamples; ++j)
        out.maxCurvature =
            std::max(out.maxCurvature, std::abs(s.curvature(a + (b - a) * j / kCurvatureSamples)));
    }
  }
  out.curvatureLimitExceeded = out.maxCurvature > options_.curvatureLimit;
  out.length = pathLen(out.path);
  out.timeSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - tStart).count();
  return out;
}

}  // namespace wmrnav
