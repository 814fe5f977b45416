#include "wmrnav/geometry/BSpline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {

namespace {

// 5-point Gauss-Legendre nodes/weights on [-1, 1]: exact for degree 9, so a span's speed (a
// square root of a polynomial) converges in very few subdivisions.
constexpr std::array<double, 5> kGLx = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                        0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGLw = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                        0.4786286704993665, 0.2369268850561891};
constexpr int kTableSubdivisions = 4;  // arc-length table nodes per span

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

BSpline::BSpline(int order, std::vector<Point> controlPoints) {
  if (order < 2 || order > kMaxOrder)
    throw InvalidArgument("BSpline: order " + std::to_string(order) + " outside [2, " +
                          std::to_string(kMaxOrder) + "]");
  auto knots = clampedUniformKnots(order, static_cast<int>(controlPoints.size()));
  init(order, std::move(controlPoints), std::move(knots));
}

BSpline::BSpline(int order, std::vector<Point> controlPoints, std::vector<double> knots) {
  init(order, std::move(controlPoints), std::move(knots));
}

std::vector<double> BSpline::clampedUniformKnots(int order, int numControlPoints) {
  if (order < 2) throw InvalidArgument("BSpline: order " + std::to_string(order) + " < 2");
  if (numControlPoints < order)
    throw InvalidArgument("BSpline: " + std::to_string(numControlPoints) +
                          " control points, order " + std::to_string(order) + " needs at least " +
                          std::to_string(order));
  const int n = numControlPoints - 1, k = order;
  std::vector<double> t(static_cast<std::size_t>(n + k + 1));
  for (int i = 0; i <= n + k; ++i) {  // eq. (26)
    if (i < k)
      t[i] = 0.0;
    else if (i <= n)
      t[i] = i - k + 1;
    else
      t[i] = n - k + 2;
  }
  return t;
}

void BSpline::init(int order, std::vector<Point> controlPoints, std::vector<double> knots) {
  if (order < 2 || order > kMaxOrder)
    throw InvalidArgument("BSpline: order " + std::to_string(order) + " outside [2, " +
                          std::to_string(kMaxOrder) + "]");
  const int np = static_cast<int>(controlPoints.size());
  if (np < order)
    throw InvalidArgument("BSpline: " + std::to_string(np) + " control points, order " +
                          std::to_string(order) + " needs at least " + std::to_string(order));
  for (int i = 0; i < np; ++i)
    if (!controlPoints[i].allFinite())
      throw InvalidArgument("BSpline: control point " + std::to_string(i) + " is not finite");
  const int n = np - 1, k = order;
  if (static_cast<int>(knots.size()) != n + k + 1)
    throw InvalidArgument("BSpline: " + std::to_string(knots.size()) + " knots given, order " +
                          std::to_string(k) + " with " + std::to_string(np) +
                          " control points needs " + std::to_string(n + k + 1));
  for (std::size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i]))
      throw InvalidArgument("BSpline: knot " + std::to_string(i) + " is not finite");
    if (i > 0 && knots[i] < knots[i - 1])
      throw InvalidArgument("BSpline: knots decrease at index " + std::to_string(i));
  }
  for (int i = k; i <= n; ++i) {  // interior knots: multiplicity at most k
    int m = 1;
    while (i + m <= n && knots[i + m] == knots[i]) ++m;
    if (m > k)
      throw InvalidArgument("BSpline: interior knot " + std::to_string(i) + " has multiplicity " +
                            std::to_string(m) + " > order " + std::to_string(k));
  }
  if (!(knots[k - 1] < knots[n + 1]))
    throw InvalidArgument("BSpline: empty parameter range (t_{k-1} = t_{n+1})");

  k_ = k;
  t_ = std::move(knots);
  cp_[0] = std::move(controlPoints);
  // Derivative splines: Q^d_j = (k - d) (Q^{d-1}_{j+1} - Q^{d-1}_j) / (t_{j+k} - t_{j+d}).
  for (int d = 1; d <= 2; ++d) {
    cp_[d].clear();
    if (k - d < 1) continue;
    const auto& prev = cp_[d - 1];
    cp_[d].resize(prev.size() - 1);
    for (std::size_t j = 0; j + 1 < prev.size(); ++j) {
      const double den = t_[j + k] - t_[j + d];
      cp_[d][j] = den > 0.0 ? Point((k - d) * (prev[j + 1] - prev[j]) / den) : Point(0.0, 0.0);
    }
  }
  // Arc-length table.
  tableT_.clear();
  cumLength_.clear();
  tableT_.push_back(tMin());
  cumLength_.push_back(0.0);
  for (int mu = k_ - 1; mu <= n; ++mu) {
    const double a = t_[mu], b = t_[mu + 1];
    if (!(b > a)) continue;
    for (int q = 1; q <= kTableSubdivisions; ++q) {
      const double lo = a + (b - a) * (q - 1) / kTableSubdivisions;
      const double hi = q == kTableSubdivisions ? b : a + (b - a) * q / kTableSubdivisions;
      const double len = adaptiveLength(lo, hi, spanLengthGL(lo, hi), 0);
      tableT_.push_back(hi);
      cumLength_.push_back(cumLength_.back() + len);
    }
  }
}

int BSpline::spanOfChecked(double t, bool leftLimit) const {
  if (!std::isfinite(t)) throw InvalidArgument("BSpline: non-finite parameter");
  const int n = numControlPoints() - 1;
  t = std::clamp(t, tMin(), tMax());
  auto first = t_.begin() + k_, last = t_.begin() + n + 1;
  int mu;
  if (leftLimit && t > tMin()) {
    mu = static_cast<int>(std::lower_bound(first, last, t) - t_.begin()) - 1;
  } else {
    mu = static_cast<int>(std::upper_bound(first, last, t) - t_.begin()) - 1;
    while (mu > k_ - 1 && !(t_[mu] < t_[mu + 1])) --mu;  // only at tMax with end multiplicity
  }
  return mu;
}

int BSpline::spanOf(double t) const {
  if (empty()) throw InvalidArgument("BSpline: empty spline");
  return spanOfChecked(t, false);
}

std::vector<int> BSpline::spans() const {
  std::vector<int> out;
  for (int mu = k_ - 1; mu < numControlPoints(); ++mu)
    if (t_[mu] < t_[mu + 1]) out.push_back(mu);
  return out;
}

double BSpline::basis(int i, int level, double u) const {
  if (empty()) throw InvalidArgument("BSpline: empty spline");
  const int nk = static_cast<int>(t_.size());
  if (level < 1 || level > k_)
    throw InvalidArgument("BSpline::basis: level " + std::to_string(level) + " outside [1, " +
                          std::to_string(k_) + "]");
  if (i < 0 || i + level >= nk)
    throw InvalidArgument("BSpline::basis: index " + std::to_string(i) + " out of range");
  if (!std::isfinite(u)) throw InvalidArgument("BSpline::basis: non-finite parameter");
  const int lastSpan = spanOfChecked(tMax(), false);
  std::array<double, kMaxOrder> N{};
  for (int j = 0; j < level; ++j) {  // eq. (24)
    const int idx = i + j;
    const bool in = (t_[idx] <= u && u < t_[idx + 1]) || (u == tMax() && idx == lastSpan);
    N[j] = in ? 1.0 : 0.0;
  }
  for (int l = 2; l <= level; ++l) {  // eq. (25), 0/0 = 0
    for (int j = 0; j + l <= level; ++j) {
      const int idx = i + j;
      double v = 0.0;
      const double d1 = t_[idx + l - 1] - t_[idx];
      const double d2 = t_[idx + l] - t_[idx + 1];
      if (d1 > 0.0) v += (u - t_[idx]) / d1 * N[j];
      if (d2 > 0.0) v += (t_[idx + l] - u) / d2 * N[j + 1];
      N[j] = v;
    }
  }
  return N[0];
}

int BSpline::basisFunctions(double u, double* out) const {
  const int mu = spanOf(u);
  u = std::clamp(u, tMin(), tMax());
  const int p = k_ - 1;
  std::array<double, kMaxOrder> left{}, right{};
  out[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - t_[mu + 1 - j];
    right[j] = t_[mu + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double den = right[r + 1] + left[j - r];
      const double temp = den > 0.0 ? out[r] / den : 0.0;
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
  return mu;
}

BSpline::Point BSpline::deBoor(int d, int mu, double t) const {
  const int kd = k_ - d;
  if (kd < 1) return Point(0.0, 0.0);
  const auto& Q = cp_[d];
  const int p = kd - 1;
  const int base = mu - k_ + 1;  // first control point index of the span at every level
  if (p == 0) return Q[base];
  std::array<Point, kMaxOrder> D;
  for (int j = 0; j <= p; ++j) D[j] = Q[base + j];
  // Level-d knots are s_j = t_{j+d}; control index base + j pairs with s_{base+j}.
  for (int r = 1; r <= p; ++r) {
    for (int j = p; j >= r; --j) {
      const int i = base + j + d;  // knot index of s_{base+j}
      const double lo = t_[i];
      const double den = t_[i + p + 1 - r] - lo;
      const double alpha = den > 0.0 ? (t - lo) / den : 0.0;
      D[j] = (1.0 - alpha) * D[j - 1] + alpha * D[j];
    }
  }
  return D[p];
}

BSpline::Point BSpline::evaluate(double t) const {
  const int mu = spanOf(t);
  return deBoor(0, mu, std::clamp(t, tMin(), tMax()));
}

BSpline::Point BSpline::derivative(double t, int d, bool leftLimit) const {
  if (d < 0 || d > 2)
    throw InvalidArgument("BSpline::derivative: order " + std::to_string(d) + " not in 0..2");
  if (empty()) throw InvalidArgument("BSpline: empty spline");
  const int mu = spanOfChecked(t, leftLimit);
  return deBoor(d, mu, std::clamp(t, tMin(), tMax()));
}

double BSpline::curvature(double t) const {
  const int mu = spanOf(t);
  t = std::clamp(t, tMin(), tMax());
  const Point v = deBoor(1, mu, t), a = deBoor(2, mu, t);
  const double s2 = v.squaredNorm();
  if (s2 == 0.0) return std::numeric_limits<double>::infinity();
  return cross(v, a) / (s2 * std::sqrt(s2));
}

double BSpline::heading(double t) const {
  const Point v = derivative(t, 1);
  if (v.squaredNorm() == 0.0) return 0.0;
  double h = std::atan2(v.y(), v.x());
  if (h == -kPi) h = kPi;  // (-pi, pi]
  return h;
}

BSpline BSpline::derivativeSpline(int d) const {
  if (empty()) throw InvalidArgument("BSpline: empty spline");
  if (d < 1 || d > std::min(2, k_ - 2))
    throw InvalidArgument("BSpline::derivativeSpline: d = " + std::to_string(d) +
                          " needs 1 <= d <= min(2, order - 2)");
  std::vector<double> knots(t_.begin() + d, t_.end() - d);
  return BSpline(k_ - d, cp_[d], std::move(knots));
}

double BSpline::spanLengthGL(double a, double b) const {
  if (!(b > a)) return 0.0;
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  const int mu = spanOfChecked(m, false);
  double s = 0.0;
  for (int q = 0; q < 5; ++q) s += kGLw[q] * deBoor(1, mu, m + h * kGLx[q]).norm();
  return s * h;
}

double BSpline::adaptiveLength(double a, double b, double whole, int depth) const {
  const double m = 0.5 * (a + b);
  const double l = spanLengthGL(a, m), r = spanLengthGL(m, b);
  // An overflowed length (control points near 1e308) never converges: stop instead of
  // recursing to full depth on every span (2^24 evaluations each).
  if (!std::isfinite(l + r) || !std::isfinite(whole)) return l + r;
  if (depth >= 24 || std::abs(l + r - whole) <= 1e-12 * std::max(1.0, whole)) return l + r;
  return adaptiveLength(a, m, l, depth + 1) + adaptiveLength(m, b, r, depth + 1);
}

double BSpline::arcLengthAt(double t) const {
  if (empty()) throw InvalidArgument("BSpline: empty spline");
  if (!std::isfinite(t)) throw InvalidArgument("BSpline: non-finite parameter");
  t = std::clamp(t, tMin(), tMax());
  // Node at or below t (nodes never straddle a knot, so the integrand is smooth in between).
  auto it = std::upper_bound(tableT_.begin(), tableT_.end(), t);
  const std::size_t j =
      static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - tableT_.begin()) - 1));
  if (j + 1 >= tableT_.size()) return cumLength_.back();
  const double lo = tableT_[j];
  if (t == lo) return cumLength_[j];
  return cumLength_[j] + adaptiveLength(lo, t, spanLengthGL(lo, t), 0);
}

double BSpline::arcLength(double t0, double t1) const { return arcLengthAt(t1) - arcLengthAt(t0); }

double BSpline::parameterAtLength(double s) const {
  if (empty()) throw InvalidArgument("BSpline: empty spline");
  if (!std::isfinite(s)) throw InvalidArgument("BSpline: non-finite arc length");
  const double L = length();
  if (s <= 0.0) return tMin();
  if (s >= L) return tMax();
  auto it = std::upper_bound(cumLength_.begin(), cumLength_.end(), s);
  const std::size_t j = static_cast<std::size_t>((it - cumLength_.begin()) - 1);
  double lo = tableT_[j], hi = tableT_[std::min(j + 1, tableT_.size() - 1)];
  const double s0 = cumLength_[j], s1 = cumLength_[std::min(j + 1, cumLength_.size() - 1)];
  if (!(hi > lo)) return lo;
  double t = s1 > s0 ? lo + (hi - lo) * (s - s0) / (s1 - s0) : lo;
  const double base = lo;
  const int mu = spanOfChecked(0.5 * (lo + hi), false);
  for (int iter = 0; iter < 60; ++iter) {
    const double f = s0 + adaptiveLength(base, t, spanLengthGL(base, t), 0) - s;
    if (std::abs(f) < 1e-11) break;
    if (f > 0.0)
      hi = t;
    else
      lo = t;
    const double speed = deBoor(1, mu, t).norm();
    double next = speed > 0.0 ? t - f / speed : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket
    if (hi - lo < 1e-15 * std::max(1.0, std::abs(hi))) break;
    t = next;
  }
  return t;
}

namespace {

struct Refiner {
  const BSpline& c;
  const Eigen::Vector2d& q;
  // Newton on g(t) = (P - q) . P' inside [lo, hi]; keeps the best point seen so it can only
  // improve on the starting sample.
  BSpline::Projection run(double t, double lo, double hi) const {
    BSpline::Projection best;
    best.t = t;
    best.point = c.evaluate(t);
    best.distance = (best.point - q).norm();
    for (int iter = 0; iter < 30; ++iter) {
      const Eigen::Vector2d p = c.evaluate(t), v = c.derivative(t, 1), a = c.derivative(t, 2);
      const double g = (p - q).dot(v);
      const double dg = v.squaredNorm() + (p - q).dot(a);
      double next;
      if (dg > 0.0)
        next = t - g / dg;
      else
        next = g > 0.0 ? lo : hi;  // concave: walk downhill to the bracket end
      next = std::clamp(next, lo, hi);
      const Eigen::Vector2d pn = c.evaluate(next);
      const double dn = (pn - q).norm();
      if (dn < best.distance) {
        best = {next, pn, dn};
      } else if (dn > best.distance) {
        next = 0.5 * (best.t + next);  // overshoot: damp
      }
      if (std::abs(next - t) < 1e-14 * std::max(1.0, std::abs(t))) break;
      t = next;
    }
    return best;
  }
};

// Candidates are the discrete local minima of the distance over the samples ts (sorted, knots
// included so that corners of low-order curves are hit exactly); the three best are refined.
BSpline::Projection refineSamples(const BSpline& c, const Eigen::Vector2d& q,
                                  const std::vector<double>& ts) {
  std::vector<double> ds(ts.size());
  for (std::size_t i = 0; i < ts.size(); ++i) ds[i] = (c.evaluate(ts[i]) - q).squaredNorm();
  std::vector<std::size_t> cand;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const bool leftOk = i == 0 || ds[i] <= ds[i - 1];
    const bool rightOk = i + 1 == ts.size() || ds[i] <= ds[i + 1];
    if (leftOk && rightOk) cand.push_back(i);
  }
  std::sort(cand.begin(), cand.end(), [&](std::size_t x, std::size_t y) { return ds[x] < ds[y]; });
  if (cand.size() > 3) cand.resize(3);
  Refiner r{c, q};
  BSpline::Projection best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i : cand) {
    const double lo = ts[i == 0 ? 0 : i - 1], hi = ts[std::min(ts.size() - 1, i + 1)];
    const auto p = r.run(ts[i], lo, hi);
    if (p.distance < best.distance) best = p;
  }
  return best;
}

}  // namespace

BSpline::Projection BSpline::project(const Point& q) const {
  if (empty()) throw InvalidArgument("BSpline: empty spline");
  if (!q.allFinite()) throw InvalidArgument("BSpline::project: non-finite point");
  const int per = 2 * k_ + 4;
  std::vector<double> ts;
  for (int mu : spans())
    for (int i = 0; i < per; ++i) ts.push_back(t_[mu] + (t_[mu + 1] - t_[mu]) * i / per);
  ts.push_back(tMax());
  return refineSamples(*this, q, ts);
}

BSpline::Projection BSpline::projectLocal(const Point& q, double tHint, double window) const {
  if (empty()) throw InvalidArgument("BSpline: empty spline");
  if (!q.allFinite() || !std::isfinite(tHint) || !std::isfinite(window) || window < 0.0)
    throw InvalidArgument("BSpline::projectLocal: bad query, hint or window");
  const double a = std::clamp(tHint - window, tMin(), tMax());
  const double b = std::clamp(tHint + window, tMin(), tMax());
  const int samples = std::clamp(static_cast<int>(std::ceil((b - a) * (2 * k_ + 4))), 1, 4096);
  std::vector<double> ts;
  for (int i = 0; i <= samples; ++i) ts.push_back(i == samples ? b : a + (b - a) * i / samples);
  for (double v : t_)
    if (v > a && v < b) ts.push_back(v);
  std::sort(ts.begin(), ts.end());
  return refineSamples(*this, q, ts);
}

BSpline BSpline::insertKnot(double t) const {
  if (empty()) throw InvalidArgument("BSpline: empty spline");
  if (!std::isfinite(t) || !(t > tMin() && t < tMax()))
    throw InvalidArgument("BSpline::insertKnot: knot outside the open parameter range");
  const int mu = spanOfChecked(t, false);
  int s = 0;
  for (double v : t_)
    if (v == t) ++s;
  if (s + 1 > k_ - 1)
    throw InvalidArgument("BSpline::insertKnot: multiplicity would exceed order - 1");
  const auto& P = cp_[0];
  const int n = numControlPoints() - 1;
  std::vector<Point> Q(static_cast<std::size_t>(n + 2));
  for (int i = 0; i <= n + 1; ++i) {
    if (i <= mu - k_ + 1) {
      Q[i] = P[i];
    } else if (i <= mu - s) {
      const double alpha = (t - t_[i]) / (t_[i + k_ - 1] - t_[i]);
      Q[i] = (1.0 - alpha) * P[i - 1] + alpha * P[i];
    } else {
      Q[i] = P[i - 1];
    }
  }
  std::vector<double> knots(t_);
  knots.insert(knots.begin() + mu + 1, t);
  return BSpline(k_, std::move(Q), std::move(knots));
}

}  // namespace wmrnav
