// Path-quality metrics with Bench-MR's definitions (shared/maps/BENCHMR.md section 4), computed
// on planar pose sequences. Distances are Euclidean in (x, y); see each field for deviations.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class CollisionWorld;

struct PathMetricsOptions {
  /// Bench-MR interpolates every solution to 500 states before evaluating it. 0 = evaluate the
  /// path as given.
  std::size_t interpolateTo = 500;
  /// Triple spacing of the curvature metrics [m].
  double curvatureSpacing = 0.3;
  /// NormalizedCurvatureMetric::max_curvature cap (Bench-MR default: DBL_MAX, i.e. none).
  double curvatureCap = std::numeric_limits<double>::max();
  /// A turn sharper than this at a vertex counts as a cusp [rad] (Bench-MR: 60 deg).
  double cuspAngle = 3.14159265358979323846 / 3.0;
};

struct PathMetrics {
  std::size_t states = 0;            ///< states evaluated (after interpolation)
  double length = 0.0;               ///< sum of Euclidean segment lengths [m]
  double maxCurvature = 0.0;         ///< max 1/R over 0.3 m non-overlapping triples [1/m]
  double normalizedCurvature = 0.0;  ///< sum kappa * (|b - a| + |c - b|) over the same triples
  double aol = 0.0;                  ///< angle over length: total |heading change| / length [rad/m]
  int cusps = 0;                     ///< vertices turning by more than cuspAngle
  std::vector<std::size_t> cuspIndices;  ///< indices (in the evaluated path) of the cusps
  double smoothness = 0.0;  ///< OMPL PathGeometric::smoothness() with Euclidean distance
  /// Footprint clearance (CollisionWorld::clearance) over the evaluated states. NaN without a
  /// world. Unlike Bench-MR (point distance field, grids only) this uses the real footprint and
  /// works on polygon maps too.
  double minClearance = std::numeric_limits<double>::quiet_NaN();
  double meanClearance = std::numeric_limits<double>::quiet_NaN();
  double medianClearance = std::numeric_limits<double>::quiet_NaN();
  double maxClearance = std::numeric_limits<double>::quiet_NaN();
  /// Some evaluated state is invalid (CollisionWorld::isValid); false without a world.
  bool collides = false;
};

/// OMPL's PathGeometric::interpolate(count) with Euclidean (x, y) segment lengths: states are
/// inserted on each segment in proportion to its length so the path has `count` states (more
/// only if it already had more; then it is returned unchanged). Yaw is interpolated along the
/// shortest angle, as Pose2's interpolate().
std::vector<Pose2> interpolatePath(const std::vector<Pose2>& path, std::size_t count = 500);

/// Sum of Euclidean (x, y) segment lengths.
double pathLength(const std::vector<Pose2>& path);
/// Bench-MR max curvature: 0 for fewer than 3 states, +inf for an empty path.
double maxCurvature(const std::vector<Pose2>& path, double spacing = 0.3);
/// Bench-MR normalised curvature (collinear triples count as kappa = 0, never NaN).
double normalizedCurvature(const std::vector<Pose2>& path, double spacing = 0.3,
                           double cap = std::numeric_limits<double>::max());
/// Total absolute heading change over the length; 0 for a path of zero length (Bench-MR
/// divides 0 by 0 there).
double angleOverLength(const std::vector<Pose2>& path);
/// Indices of the vertices where the heading turns by more than `angle`.
std::vector<std::size_t> cuspIndices(const std::vector<Pose2>& path,
                                     double angle = 3.14159265358979323846 / 3.0);
/// OMPL smoothness with Euclidean (x, y) distances.
double smoothness(const std::vector<Pose2>& path);

/// All metrics; `world` (optional) adds clearance and collision.
/// @throws InvalidArgument for a non-finite pose or bad options.
PathMetrics computePathMetrics(const std::vector<Pose2>& path,
                               const CollisionWorld* world = nullptr,
                               const PathMetricsOptions& options = {});

}  // namespace wmrnav
