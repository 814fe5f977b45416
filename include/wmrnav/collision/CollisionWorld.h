// FCL-backed collision queries for the robot's real footprint against a scene's obstacles:
// poses, straight swept motions (SE(2) interpolation) and clearances, with one contact rule
// (distance <= kContactEpsilon: touching counts, as in Bench-MR's separating-axis test).
//
// Why FCL and not sampling: the narrow phase is exact GJK distance on planar convex pieces and
// swept motions use conservative advancement, so a motion can never step over a thin obstacle.
// How the shapes, the broad phase, the grid's outside and the swept checks are built:
// docs/collision.md.
#pragma once

#include <cstddef>
#include <memory>

#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

/// Built once per scene; all queries are const and thread-safe (no shared mutable state), so
/// parallel simulations may share one world.
class CollisionWorld {
 public:
  /// Distance [m] at or below which two shapes count as touching.
  static constexpr double kContactEpsilon = 1e-9;
  /// GJK tolerance handed to FCL (GST_INDEP). FCL's GJK stops when a new support point lies
  /// within sqrt(tol) (3e-8 m) of a recent one and reports contact when the origin is within
  /// tol of its simplex. On polygons GJK converges by repeating a vertex pair exactly, so only
  /// edges shorter than ~3e-8 m could end it early; FCL's default (1e-6, i.e. 1 mm for the
  /// repeat test) is far too coarse for 1e-9 verdicts.
  static constexpr double kGjkTolerance = 1e-15;
  /// Iteration cap of motionInCollision's conservative advancement.
  static constexpr int kMaxAdvanceSteps = 20000;

  /// Copies what it needs from the scene (obstacles, grid, robot footprint, bounds).
  /// Throws GeometryError for an invalid obstacle or footprint polygon.
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Footprint at pose overlaps an obstacle (touching counts), or, on grid maps, a blocked cell
  /// or the area beyond the grid. Does not look at the planning bounds.
  /// All pose queries throw InvalidArgument for a non-finite pose.
  bool inCollision(const Pose2& pose) const;
  /// Reference point inside the planning bounds and footprint collision-free.
  bool isValid(const Pose2& pose) const;
  /// Distance from the footprint at pose to the nearest obstacle, >= 0 (0 when in collision).
  /// +infinity when the scene has no obstacles.
  double clearance(const Pose2& pose) const;
  /// min(clearance(pose), maxDistance); cheaper, since obstacles farther than maxDistance are
  /// pruned by their bounding boxes.
  double clearance(const Pose2& pose, double maxDistance) const;
  /// True when the footprint swept from a to b (linear in x, y; shortest-angle yaw) touches an
  /// obstacle anywhere, including at a and b. No collision between samples can be missed.
  /// A pure translation (equal yaw) is decided exactly by one swept-hull query; motions that
  /// turn by conservative advancement (FCL distance queries, at most kMaxAdvanceSteps).
  bool motionInCollision(const Pose2& a, const Pose2& b) const;

  /// min(maxDistance, distance from the obstacles to the convex hull of the footprint placed
  /// at a and at b), per convex footprint piece (the hull of piece(a) and piece(b)), 0 when it
  /// touches. A second-order certificate for curved motions: when every footprint vertex stays
  /// within delta of its chord from a to b (for a C^2 motion, delta <= L^2 / 8 * max |vertex
  /// acceleration| over a parameter interval of length L), the whole motion is free if the
  /// result exceeds delta. Unlike clearance(pose), it does not shrink to zero when the motion
  /// merely runs close beside an obstacle (the B-spline smoother's verification uses it there).
  /// Does not look at the planning bounds.
  double sweptHullClearance(const Pose2& a, const Pose2& b, double maxDistance) const;

  const Bounds& bounds() const;
  /// The footprint used (robot frame). Empty for a point robot.
  const Polygon& footprint() const;
  /// Max vertex distance of the footprint from the reference point (0 for a point robot).
  double circumscribedRadius() const;
  /// Radius of the largest reference-centred disc inside the footprint.
  double inscribedRadius() const;
  /// Number of convex FCL shapes the obstacles were turned into (diagnostics, tests).
  std::size_t obstacleShapeCount() const;
  /// Number of convex pieces of the footprint (1 for a point robot).
  std::size_t footprintPieceCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wmrnav
