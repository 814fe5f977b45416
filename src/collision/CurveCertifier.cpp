#include "wmrnav/collision/CurveCertifier.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wmrnav/core/Angle.h"

namespace wmrnav {
namespace {

using Point = Eigen::Vector2d;

double headingOf(const Point& d) { return wrapAngle(std::atan2(d.y(), d.x())); }

/// Distance from the origin to the segment [a, b].
double originToSegment(const Point& a, const Point& b) {
  const Point d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp(-a.dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + t * d).norm();
}

/// Distance from the origin to the convex hull of pts (0 when the hull contains it). The hull
/// boundary is made of segments between the points, so outside the hull the minimum over all
/// pairs is exact; inside-ness is decided by the sign pattern of the hull's edges.
double originToHull(const std::vector<Point>& pts) {
  if (pts.size() == 1) return pts[0].norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j)
      best = std::min(best, originToSegment(pts[i], pts[j]));
  if (best == 0.0 || pts.size() < 3) return best;
  // The origin is inside iff no point set lies entirely on one side of a line through the
  // origin, i.e. every direction from the origin has a point at angle < pi on both sides.
  std::vector<double> ang;
  for (const Point& p : pts) ang.push_back(std::atan2(p.y(), p.x()));
  std::sort(ang.begin(), ang.end());
  double maxGap = ang.front() + 2.0 * kPi - ang.back();
  for (std::size_t i = 1; i < ang.size(); ++i) maxGap = std::max(maxGap, ang[i] - ang[i - 1]);
  return maxGap < kPi ? 0.0 : best;
}

}  // namespace

CurveCertifier::CurveCertifier(const CollisionWorld& world, double sampleStep, double flip,
                               double margin)
    : world_(world),
      sampleStep_(sampleStep),
      flip_(flip),
      margin_(margin > 0.0 ? margin : 0.0),
      R_(world.circumscribedRadius()) {}

// The footprint buffered by margin_ (Minkowski sum with a disc) is exactly margin_ closer to
// every obstacle, and a disc does not turn, so its points move no farther than the footprint's:
// every bound below holds for it unchanged with these two queries.
double CurveCertifier::clearance(const Pose2& p, double maxDistance) const {
  return world_.clearance(p, maxDistance + margin_) - margin_;
}

double CurveCertifier::hullClearance(const Pose2& a, const Pose2& b, double maxDistance) const {
  return world_.sweptHullClearance(a, b, maxDistance + margin_) - margin_;
}

CurveCertifier::Certificate CurveCertifier::certifySpan(const BSpline& s, int mu) const {
  Certificate r;
  const int k = s.order();
  const std::vector<double>& t = s.knots();
  const std::vector<Point>& cp = s.controlPoints();
  const Bounds& B = world_.bounds();
  for (int i = mu - k + 1; i <= mu; ++i)
    if (!B.contains(cp[i].x(), cp[i].y())) return r;  // convex hull may leave the bounds
  // Hull bounds over the span from the derivative control points (de Boor's formula):
  // P' = sum Q_i B_i, P'' = sum A_j C_j with convex weights, so |P''| <= amax,
  // |P' x P''| <= max |Q_i x A_j| and |P'| >= vmin (distance from the origin to hull(Q)).
  std::vector<Point> Q, A;
  for (int i = mu - k + 1; i <= mu - 1; ++i)
    Q.push_back((k - 1) * (cp[i + 1] - cp[i]) / (t[i + k] - t[i + 1]));
  for (int j = 0; j + 1 < static_cast<int>(Q.size()); ++j) {
    const int i = mu - k + 1 + j;
    A.push_back((k - 2) * (Q[j + 1] - Q[j]) / (t[i + k] - t[i + 2]));
  }
  // Third derivative (k >= 4) for the local turn-rate bound below.
  std::vector<Point> J;
  for (int j = 0; j + 1 < static_cast<int>(A.size()); ++j) {
    const int i = mu - k + 1 + j;
    J.push_back((k - 3) * (A[j + 1] - A[j]) / (t[i + k] - t[i + 3]));
  }
  double vmax = 0.0, amax = 0.0, xmax = 0.0, jmax = 0.0;
  for (const Point& q : Q) vmax = std::max(vmax, q.norm());
  for (const Point& a : A) amax = std::max(amax, a.norm());
  for (const Point& j : J) jmax = std::max(jmax, j.norm());
  for (const Point& q : Q)
    for (const Point& a : A) xmax = std::max(xmax, std::abs(q.x() * a.y() - q.y() * a.x()));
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
      tdd = std::min(thetaDDSpan,
                     jmax / vloc + 2.0 * aloc * aloc / (vloc * vloc));  // |P' x P''| <= |P'| |P''|
    }
    const double turn = std::min(kPi, w * H);
    return H * H * (aloc + R_ * (tdd + w * w)) / 8.0 + R_ * turn * turn / 8.0;
  };
  const double t0 = t[mu], t1 = t[mu + 1];
  // From tc, footprint points move at most D(d) = (|P'(tc)| + R omega) d + amax d^2 / 2 up to
  // tc + d (|P'| grows by at most amax per unit of t); Dinv solves D(d) = c.
  auto Dinv = [&](double b, double c) { return 2.0 * c / (b + std::sqrt(b * b + 2.0 * amax * c)); };
  const double eps = CollisionWorld::kContactEpsilon;
  double certified = t0;  // curve and chords certified free up to here
  bool haveCert = false;
  double omegaNow = omegaSpan;  // turn-rate estimate for the sample spacing
  double tc = t0;
  for (int steps = 0; tc < t1; ++steps) {
    if (steps >= kMaxSamplesPerSpan) return r;
    const Point pos = s.evaluate(tc);
    const Point d1 = s.derivative(tc, 1);
    const Pose2 pose(pos.x(), pos.y(), wrapAngle(headingOf(d1) + flip_));
    r.samples.push_back(pose);
    const double v = d1.norm();
    // Next sample: spacing <= sampleStep (same bound with R = 0) and turn ~<= kMaxSampleTurn.
    double dt = Dinv(v, sampleStep_ * (1.0 - 1e-5));  // margin for the end snap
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
      const double c = clearance(pose, std::max(need * (1.0 + 1e-9) + 1e-9, 2.0 * kGrazeClearance));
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
          const Point pe = s.evaluate(te);
          const Pose2 end(pe.x(), pe.y(), wrapAngle(headingOf(s.derivative(te, 1)) + flip_));
          ++r.queries;
          if (hullClearance(pose, end, dev * (1.0 + 1e-6) + 2.0 * eps) > dev + eps) {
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
        const Point pp = s.evaluate(tp);
        ++r.queries;
        const Pose2 probe(pp.x(), pp.y(), wrapAngle(headingOf(s.derivative(tp, 1)) + flip_));
        if (clearance(probe, 2.0 * kGrazeClearance) <= kGrazeClearance) {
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

CurveCertifier::Certificate CurveCertifier::certify(const BSpline& s) const {
  Certificate out;
  const int n = static_cast<int>(s.controlPoints().size()) - 1;
  for (int mu = s.order() - 1; mu <= n; ++mu) {
    Certificate span = certifySpan(s, mu);
    out.queries += span.queries;
    if (!span.free) {
      out.samples.clear();
      return out;
    }
    out.samples.insert(out.samples.end(), span.samples.begin(), span.samples.end());
  }
  const Point end = s.evaluate(s.tMax());
  out.samples.emplace_back(end.x(), end.y(),
                           wrapAngle(headingOf(s.derivative(s.tMax(), 1)) + flip_));
  out.free = true;
  return out;
}

}  // namespace wmrnav
