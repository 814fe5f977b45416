// Curve-level properties of wmrnav::BSpline: clamped ends, convex hull, continuity, derivatives,
// affine invariance, local control, arc length, projection and knot insertion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/geometry/BSpline.h"

namespace wmrnav {
namespace {

using P = Eigen::Vector2d;

std::vector<P> randomPoints(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-5.0, 5.0);
  std::vector<P> v;
  for (int i = 0; i < count; ++i) v.emplace_back(U(rng) + 2.0 * i, U(rng));
  return v;
}

double cross(const P& a, const P& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<BSpline> splines() {
  std::vector<BSpline> out;
  unsigned seed = 1;
  for (int k = 2; k <= 6; ++k)
    for (int np : {k, k + 2, 11}) out.emplace_back(k, randomPoints(np, seed++));
  out.emplace_back(4, randomPoints(8, 99),
                   std::vector<double>{0, 0, 0, 0, 0.3, 1.0, 1.7, 2.5, 4, 4, 4, 4});
  return out;
}

// Monotone-chain hull, then point-in-convex-polygon with tolerance.
bool inHull(std::vector<P> pts, const P& q, double tol) {
  std::sort(pts.begin(), pts.end(),
            [](const P& a, const P& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<P> h;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t base = h.size();
    for (const P& p : pts) {
      while (h.size() >= base + 2 && cross(h[h.size() - 1] - h[h.size() - 2], p - h[h.size() - 2]) <= 0)
        h.pop_back();
      h.push_back(p);
    }
    h.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  if (h.size() < 3) {  // degenerate hull: a segment (or point)
    const P a = pts.front(), b = pts.back();
    const P d = b - a;
    const double L2 = d.squaredNorm();
    const double s = L2 > 0 ? std::clamp((q - a).dot(d) / L2, 0.0, 1.0) : 0.0;
    return (a + s * d - q).norm() <= tol;
  }
  for (std::size_t i = 0; i < h.size(); ++i) {
    const P e = h[(i + 1) % h.size()] - h[i];
    if (cross(e, q - h[i]) < -tol * e.norm()) return false;
  }
  return true;
}

TEST(BSplineCurve, ClampedEndsAndEndTangents) {
  for (const auto& c : splines()) {
    const auto& p = c.controlPoints();
    const int n = c.numControlPoints() - 1;
    EXPECT_NEAR((c.evaluate(c.tMin()) - p[0]).norm(), 0.0, 1e-12);
    EXPECT_NEAR((c.evaluate(c.tMax()) - p[n]).norm(), 0.0, 1e-12);
    const P d0 = c.derivative(c.tMin()), d1 = c.derivative(c.tMax());
    const P e0 = p[1] - p[0], e1 = p[n] - p[n - 1];
    EXPECT_NEAR(cross(d0, e0), 0.0, 1e-9 * d0.norm() * e0.norm());
    EXPECT_GT(d0.dot(e0), 0.0);
    EXPECT_NEAR(cross(d1, e1), 0.0, 1e-9 * d1.norm() * e1.norm());
    EXPECT_GT(d1.dot(e1), 0.0);
  }
}

TEST(BSplineCurve, EvaluateIsSumOfBasisTimesControlPoints) {
  for (const auto& c : splines()) {
    for (int s = 0; s <= 200; ++s) {
      const double u = c.tMin() + (c.tMax() - c.tMin()) * s / 200.0;
      P sum(0, 0);
      for (int i = 0; i < c.numControlPoints(); ++i)
        sum += c.basis(i, c.order(), u) * c.controlPoints()[i];
      EXPECT_NEAR((c.evaluate(u) - sum).norm(), 0.0, 1e-11);
    }
  }
}

TEST(BSplineCurve, ConvexHullProperty) {
  for (const auto& c : splines()) {
    for (int mu : c.spans()) {
      const int f = c.firstControlPointOfSpan(mu);
      std::vector<P> win(c.controlPoints().begin() + f, c.controlPoints().begin() + f + c.order());
      const double a = c.knots()[mu], b = c.knots()[mu + 1];
      for (int s = 0; s <= 50; ++s) {
        const double u = a + (b - a) * s / 50.0;
        EXPECT_TRUE(inHull(win, c.evaluate(u), 1e-9)) << "span " << mu << " u " << u;
      }
    }
  }
}

TEST(BSplineCurve, ContinuityAtInteriorKnots) {
  int jumps = 0;
  for (const auto& c : splines()) {
    const auto& t = c.knots();
    for (int mu : c.spans()) {
      if (mu == c.spans().front()) continue;
      const double u = t[mu];
      int mult = 0;
      for (double v : t) mult += v == u;
      const int cont = c.order() - 1 - mult;  // C^{k-1-m} at a knot of multiplicity m
      for (int d = 0; d <= std::min(2, c.order() - 1); ++d) {
        const P l = c.derivative(u, d, true), r = c.derivative(u, d, false);
        if (d <= cont) {
          EXPECT_NEAR((l - r).norm(), 0.0, 1e-9 * std::max(1.0, r.norm()))
              << "k=" << c.order() << " d=" << d << " u=" << u;
        } else if ((l - r).norm() > 1e-6) {
          ++jumps;  // derivative k-1 jumps for generic control points
        }
      }
    }
  }
  EXPECT_GT(jumps, 0) << "the left/right limits must be able to differ";
}

TEST(BSplineCurve, DerivativesMatchFiniteDifferences) {
  for (const auto& c : splines()) {
    for (int mu : c.spans()) {
      const double a = c.knots()[mu], b = c.knots()[mu + 1];
      for (double f : {0.2, 0.5, 0.8}) {
        const double u = a + f * (b - a), h = 1e-5 * (b - a);
        const P fd1 = (c.evaluate(u + h) - c.evaluate(u - h)) / (2 * h);
        const P fd2 = (c.derivative(u + h) - c.derivative(u - h)) / (2 * h);
        const P d1 = c.derivative(u, 1), d2 = c.derivative(u, 2);
        EXPECT_NEAR((fd1 - d1).norm(), 0.0, 1e-6 * std::max(1.0, d1.norm()));
        EXPECT_NEAR((fd2 - d2).norm(), 0.0, 1e-5 * std::max(1.0, d2.norm()));
        // Curvature from the definition.
        const double kappa = cross(d1, d2) / std::pow(d1.norm(), 3);
        EXPECT_NEAR(c.curvature(u), kappa, 1e-9 * std::max(1.0, std::abs(kappa)));
      }
    }
    if (c.order() >= 3) {  // the derivative spline agrees with derivative()
      const BSpline ds = c.derivativeSpline(1);
      EXPECT_EQ(ds.order(), c.order() - 1);
      for (int s = 0; s <= 40; ++s) {
        const double u = c.tMin() + (c.tMax() - c.tMin()) * s / 40.0;
        EXPECT_NEAR((ds.evaluate(u) - c.derivative(u)).norm(), 0.0, 1e-9);
      }
    }
  }
}

TEST(BSplineCurve, QuadraticBezierCurvatureAndLength) {
  // k = 3, n = 2: knots {0,0,0,1,1,1}, a parabola x = 2t, y = 2t(1 - t).
  BSpline c(3, {P(0, 0), P(1, 1), P(2, 0)});
  EXPECT_NEAR(c.curvature(0.5), -1.0, 1e-14);  // right turn: negative
  // kappa(t) = -4 * 2 / |v|^3 with |v| = 2 sqrt(1 + (1 - 2t)^2)
  const double v0 = 2 * std::sqrt(2.0);
  EXPECT_NEAR(c.curvature(0.0), -8.0 / (v0 * v0 * v0), 1e-14);
  EXPECT_NEAR(c.length(), std::sqrt(2.0) + std::asinh(1.0), 1e-12);
  // s(t) = (w sqrt(1 + w^2) + asinh w) / 2 evaluated from w = 1 - 2t to 1.
  auto F = [](double w) { return 0.5 * (w * std::sqrt(1 + w * w) + std::asinh(w)); };
  for (double t : {0.1, 0.37, 0.5, 0.9}) EXPECT_NEAR(c.arcLengthAt(t), F(1) - F(1 - 2 * t), 1e-12);
  BSpline left(3, {P(0, 0), P(1, -1), P(2, 0)});
  EXPECT_NEAR(left.curvature(0.5), 1.0, 1e-14);
}

TEST(BSplineCurve, AffineInvariance) {
  Eigen::Matrix2d A;
  A << 1.3, -0.4, 0.7, 0.9;
  const P b(3.0, -2.0);
  for (const auto& c : splines()) {
    std::vector<P> q;
    for (const P& p : c.controlPoints()) q.push_back(A * p + b);
    const BSpline d(c.order(), q, c.knots());
    for (int s = 0; s <= 100; ++s) {
      const double u = c.tMin() + (c.tMax() - c.tMin()) * s / 100.0;
      EXPECT_NEAR((d.evaluate(u) - (A * c.evaluate(u) + b)).norm(), 0.0, 1e-11);
    }
  }
}

TEST(BSplineCurve, LocalControl) {
  for (const auto& c : splines()) {
    const auto& t = c.knots();
    for (int j = 0; j < c.numControlPoints(); ++j) {
      auto q = c.controlPoints();
      q[j] += P(0.7, -1.1);
      const BSpline d(c.order(), q, t);
      bool changedInside = false;
      for (int s = 0; s <= 300; ++s) {
        const double u = c.tMin() + (c.tMax() - c.tMin()) * s / 300.0;
        const double diff = (d.evaluate(u) - c.evaluate(u)).norm();
        if (u < t[j] || u > t[j + c.order()]) {
          EXPECT_EQ(diff, 0.0) << "point " << j << " moved the curve at u=" << u;
        } else if (diff > 1e-6) {
          changedInside = true;
        }
      }
      EXPECT_TRUE(changedInside);
    }
  }
}

TEST(BSplineCurve, StraightLineLength) {
  // Collinear control points in increasing order: the curve is the segment P0-Pn.
  const P d = P(3, 4).normalized();
  for (int k = 2; k <= 5; ++k) {
    std::vector<P> pts;
    for (double s : {0.0, 0.5, 2.0, 2.2, 5.0, 9.0, 10.0}) pts.push_back(P(1, 1) + s * d);
    BSpline c(k, pts);
    EXPECT_NEAR(c.length(), 10.0, 1e-11) << "k=" << k;
    for (double s : {0.0, 1.0, 3.3, 7.5, 10.0}) {
      const double u = c.parameterAtLength(s);
      EXPECT_NEAR((c.evaluate(u) - (P(1, 1) + s * d)).norm(), 0.0, 1e-9);
      EXPECT_NEAR(c.curvature(u), 0.0, 1e-9);
    }
  }
}

TEST(BSplineCurve, ArcLengthAgainstPolylineAndInverse) {
  for (const auto& c : splines()) {
    double poly = 0;
    for (int mu : c.spans()) {  // per span, so corners of k = 2 curves are sample points
      const double a = c.knots()[mu], b = c.knots()[mu + 1];
      P prev = c.evaluate(a);
      const int N = 20000;
      for (int s = 1; s <= N; ++s) {
        const P p = c.evaluate(a + (b - a) * s / N);
        poly += (p - prev).norm();
        prev = p;
      }
    }
    EXPECT_NEAR(c.length(), poly, 1e-6 * poly);
    EXPECT_GE(c.length(), poly - 1e-9);  // a chord sum never exceeds the length
    for (double f : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      const double s = f * c.length();
      const double u = c.parameterAtLength(s);
      EXPECT_NEAR(c.arcLengthAt(u), s, 1e-9);
    }
  }
}

TEST(BSplineCurve, ProjectionIsClosestPoint) {
  std::mt19937 rng(3);
  for (const auto& c : splines()) {
    std::vector<P> dense;
    const int N = 20000;
    for (int s = 0; s <= N; ++s) dense.push_back(c.evaluate(c.tMin() + (c.tMax() - c.tMin()) * s / N));
    std::uniform_real_distribution<double> U(-8.0, 30.0), V(-8.0, 8.0);
    for (int trial = 0; trial < 20; ++trial) {
      const P q(U(rng), V(rng));
      double best = 1e300;
      for (const P& p : dense) best = std::min(best, (p - q).norm());
      const auto pr = c.project(q);
      EXPECT_LE(pr.distance, best + 1e-9);
      EXPECT_GE(pr.distance, best - 1e-3);  // dense sampling is within ~1e-3 of the true minimum
      EXPECT_NEAR((c.evaluate(pr.t) - q).norm(), pr.distance, 1e-12);
      // Local search from the answer's neighbourhood finds the same point.
      const auto loc = c.projectLocal(q, pr.t + 0.3, 1.0);
      EXPECT_NEAR(loc.distance, pr.distance, 1e-9);
    }
  }
}

TEST(BSplineCurve, ProjectionOfPointsOnTheCurve) {
  BSpline c(4, randomPoints(9, 5));
  for (int s = 0; s <= 30; ++s) {
    const double u = c.tMin() + (c.tMax() - c.tMin()) * s / 30.0;
    const auto pr = c.project(c.evaluate(u));
    EXPECT_NEAR(pr.distance, 0.0, 1e-9);
  }
}

TEST(BSplineCurve, KnotInsertionKeepsTheCurve) {
  for (const auto& c : splines()) {
    if (c.order() < 3) continue;
    const double tin = c.tMin() + 0.37 * (c.tMax() - c.tMin());
    const BSpline d = c.insertKnot(tin);
    EXPECT_EQ(d.numControlPoints(), c.numControlPoints() + 1);
    EXPECT_EQ(d.knots().size(), c.knots().size() + 1);
    for (int s = 0; s <= 200; ++s) {
      const double u = c.tMin() + (c.tMax() - c.tMin()) * s / 200.0;
      EXPECT_NEAR((d.evaluate(u) - c.evaluate(u)).norm(), 0.0, 1e-11);
    }
    // Again at the same value (multiplicity 2) when the order allows it.
    if (c.order() >= 4) {
      const BSpline e = d.insertKnot(tin);
      for (int s = 0; s <= 50; ++s) {
        const double u = c.tMin() + (c.tMax() - c.tMin()) * s / 50.0;
        EXPECT_NEAR((e.evaluate(u) - c.evaluate(u)).norm(), 0.0, 1e-11);
      }
    }
  }
  BSpline c(3, randomPoints(5, 1));
  EXPECT_THROW(c.insertKnot(c.tMin()), InvalidArgument);
  EXPECT_THROW(c.insertKnot(c.tMax() + 1), InvalidArgument);
  EXPECT_THROW(c.insertKnot(1.0).insertKnot(1.0), InvalidArgument);  // k = 3: multiplicity <= 2
}

TEST(BSplineCurve, HeadingWrapped) {
  BSpline c(3, {P(0, 0), P(-1, 0), P(-2, 0)});
  EXPECT_DOUBLE_EQ(c.heading(0.5), kPi);
}

}  // namespace
}  // namespace wmrnav
