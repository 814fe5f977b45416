// Planar B-spline curves of order k (degree k - 1), as in the paper's eqs. (23)-(26):
//   P(t) = sum_{i=0..n} P_i N_{i,k}(t),
// basis functions by the Cox-de Boor recursion (0/0 = 0), clamped uniform knots by eq. (26)
// unless the caller gives its own non-decreasing knot vector.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace wmrnav {

class BSpline {
 public:
  using Point = Eigen::Vector2d;
  /// Evaluation works on fixed-size stack buffers (no allocation per call), so the order is
  /// bounded. Degree 15 is far beyond anything a path needs.
  static constexpr int kMaxOrder = 16;

  /// Closest point on the curve to a query point.
  struct Projection {
    double t = 0.0;         ///< parameter of the closest point
    Point point{0.0, 0.0};  ///< P(t)
    double distance = 0.0;  ///< |P(t) - query|
  };

  /// Empty spline (no control points); only empty(), order() and assignment are meaningful.
  BSpline() = default;
  /// Clamped uniform knots by eq. (26); parameter range [0, n - k + 2].
  /// @throws InvalidArgument when k < 2, k > kMaxOrder, fewer than k control points, or a
  ///         non-finite control point.
  BSpline(int order, std::vector<Point> controlPoints);
  /// User knot vector t_0..t_{n+k} (n + k + 1 values, non-decreasing, finite, no interior knot of
  /// multiplicity > k, t_{k-1} < t_{n+1}). The parameter range is [t_{k-1}, t_{n+1}].
  /// @throws InvalidArgument on any violation.
  BSpline(int order, std::vector<Point> controlPoints, std::vector<double> knots);

  /// The knot vector of eq. (26) for n + 1 = numControlPoints.
  /// @throws InvalidArgument when order < 2 or numControlPoints < order.
  static std::vector<double> clampedUniformKnots(int order, int numControlPoints);

  bool empty() const { return cp_[0].empty(); }
  int order() const { return k_; }
  int degree() const { return k_ - 1; }
  /// n + 1.
  int numControlPoints() const { return static_cast<int>(cp_[0].size()); }
  const std::vector<Point>& controlPoints() const { return cp_[0]; }
  const std::vector<double>& knots() const { return t_; }
  double tMin() const { return t_[k_ - 1]; }
  double tMax() const { return t_[cp_[0].size()]; }

  /// Knot-span index mu with t_mu <= t < t_{mu+1}, k - 1 <= mu <= n; t is clamped to
  /// [tMin, tMax] and t = tMax maps to the last non-empty span (the curve is closed there).
  /// @throws InvalidArgument for non-finite t.
  int spanOf(double t) const;
  /// Indices mu of the non-empty spans, in increasing order.
  std::vector<int> spans() const;

  /// N_{i,level}(u) by the Cox-de Boor recursion (24)-(25), 0/0 = 0, for 1 <= level <= order,
  /// 0 <= i <= (number of knots) - level - 1. Eq. (24) is half-open; to make P(tMax) = P_n the
  /// last non-empty interval is taken closed at u = tMax (the usual convention). Slow
  /// (O(level^2) per call); for evaluation use basisFunctions().
  double basis(int i, int level, double u) const;
  /// All non-zero order-k basis values at u: out[j] = N_{mu-k+1+j, k}(u), j = 0..k-1, where
  /// mu = spanOf(u) is returned. out must hold order() values.
  int basisFunctions(double u, double* out) const;

  /// P(t) by de Boor's algorithm; t is clamped to [tMin, tMax].
  Point evaluate(double t) const;
  Point operator()(double t) const { return evaluate(t); }
  /// d-th derivative (d = 0, 1, 2) from the derivative splines (exact, not finite differences).
  /// With leftLimit, at a knot the polynomial piece of the span to the left is used (the
  /// left-hand limit); otherwise the right-hand one (left at tMax).
  Point derivative(double t, int d = 1, bool leftLimit = false) const;
  /// Signed curvature (x'y'' - y'x'') / |P'|^3, positive when turning left (CCW). Infinite
  /// where the parametric speed vanishes (a possible cusp; conservative).
  double curvature(double t) const;
  /// Tangent heading atan2(y', x') in (-pi, pi]; 0 where the speed vanishes.
  double heading(double t) const;

  /// The d-th derivative as a spline of order k - d over the inner knots (d <= k - 1).
  BSpline derivativeSpline(int d = 1) const;

  /// Total arc length (adaptive Gauss-Legendre per span, ~1e-10 relative).
  double length() const { return cumLength_.empty() ? 0.0 : cumLength_.back(); }
  /// Arc length from tMin to t.
  double arcLengthAt(double t) const;
  /// Arc length between two parameters (signed: negative when t1 < t0).
  double arcLength(double t0, double t1) const;
  /// Parameter t with arcLengthAt(t) = s (s clamped to [0, length()]): table lookup, then
  /// Newton on s(t) safeguarded by bisection. |error in s| < 1e-9 m.
  double parameterAtLength(double s) const;

  /// Global closest point: coarse sampling of every span, then Newton on (P - q) . P' = 0
  /// from the best candidates. Exact up to ~1e-10 for curves whose spans are not
  /// pathologically wiggly (each span sampled at 2k + 4 points).
  Projection project(const Point& q) const;
  /// Local closest point for trackers: searches only t in [tHint - window, tHint + window]
  /// (parameter units; one unit = one span for uniform knots).
  Projection projectLocal(const Point& q, double tHint, double window = 1.0) const;

  /// Boehm knot insertion: same curve, one more knot (value t in (tMin, tMax)) and one more
  /// control point. @throws InvalidArgument when t is outside the open range or would exceed
  /// multiplicity k - 1 (the curve would lose continuity).
  BSpline insertKnot(double t) const;

  /// Convex hull property helper: control points P_{mu-k+1..mu} that govern span mu.
  int firstControlPointOfSpan(int mu) const { return mu - k_ + 1; }

 private:
  void init(int order, std::vector<Point> controlPoints, std::vector<double> knots);
  /// de Boor at level d (derivative spline d) for parameter t inside span mu.
  Point deBoor(int d, int mu, double t) const;
  int spanOfChecked(double t, bool leftLimit) const;
  double spanLengthGL(double a, double b) const;
  double adaptiveLength(double a, double b, double whole, int depth) const;

  int k_ = 0;
  std::vector<double> t_;
  /// cp_[d] = control points of the d-th derivative spline (d = 0, 1, 2).
  std::vector<Point> cp_[3];
  /// Arc-length table: parameter nodes (span boundaries and quarter points) and the arc length
  /// from tMin to each node.
  std::vector<double> tableT_, cumLength_;
};

}  // namespace wmrnav
