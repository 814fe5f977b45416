// FCL-backed collision queries for the robot's real footprint against a scene's obstacles.
//
// How it works (FCL 0.7, double precision):
// * Geometry lives in the z = 0 plane as zero-thickness FCL shapes, so FCL's GJK solves the
//   planar problem directly (extruded prisms give the same answer with twice the support work).
//   Convex obstacles become fcl::Convex (fcl::Box when they are rectangles); non-convex ones are
//   split into convex pieces (ear clipping + Hertel–Mehlhorn, ConvexDecomposition.h). Grid
//   maps' blocked cells are merged into rectangles (fcl::Box). All pieces sit in one
//   fcl::DynamicAABBTreeCollisionManager with exact world AABBs.
// * The footprint (robot frame) is split into convex pieces the same way; a point robot (empty
//   footprint) is a zero-size fcl::Box, i.e. a point for GJK.
// * Narrow phase: fcl::distance with the GST_INDEP GJK solver and tolerance kGjkTolerance. The
//   intersection test uses the distance too (fcl::collide would run EPA on every overlapping
//   pair although no contact is needed). Two shapes collide when their distance is
//   <= kContactEpsilon, so touching counts, as in Bench-MR's separating-axis test.
// * Beyond a grid's edges: when the grid's unknownIsOccupied() is true (the default) everything
//   outside the grid is blocked. This is tested exactly and directly (footprint vertices
//   against the open grid rectangle) instead of with frame boxes, so poses arbitrarily far
//   outside are caught too; the distance to that region enters clearance().
// * Swept motion: conservative advancement. Between a and b every footprint point moves at most
//   |Δp| + R·|Δθ| per unit of the interpolation parameter (R = circumscribed radius), so from
//   parameter t with clearance c the motion is safe up to t + c / (|Δp| + R|Δθ|). The motion
//   collides when the clearance at some visited t is <= kContactEpsilon. This cannot step over
//   a thin obstacle (unlike fixed-resolution sampling) and ends early once the clearance
//   exceeds what the rest of the motion can cover. After kMaxAdvanceSteps steps (a motion
//   grazing an obstacle within ~length / kMaxAdvanceSteps) it reports a collision,
//   conservatively. A pure translation is one exact swept-hull query; a turn in place is first
//   decided from 1-7 sub-arc hulls (each dilated by the arc's bulge and twice the advancement's
//   grazing resolution: clear -> the advancement would return free; a sub-arc end in collision
//   -> it would return a collision), the advancement running only when those are undecided.
// * Thread safety: the FCL objects built here are never modified after construction; queries
//   use only stack data and one thread-local scratch query object (FCL's CollisionObject
//   constructor writes into its geometry, so query objects are not built on shared shapes).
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
