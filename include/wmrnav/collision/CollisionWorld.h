// FCL-backed collision queries for the robot's real footprint against a scene's obstacles.
#pragma once

#include <memory>

#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

/// Built once per scene; all queries are const and thread-safe (no shared mutable state), so
/// parallel simulations may share one world.
class CollisionWorld {
 public:
  /// Copies what it needs from the scene (obstacles, grid, robot footprint, bounds).
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Footprint at pose overlaps an obstacle (touching counts), or, on grid maps, a blocked cell
  /// or the area beyond the grid. Does not look at the planning bounds.
  bool inCollision(const Pose2& pose) const;
  /// Reference point inside the planning bounds and footprint collision-free.
  bool isValid(const Pose2& pose) const;
  /// Distance from the footprint at pose to the nearest obstacle, >= 0 (0 when in collision).
  /// +infinity when the scene has no obstacles.
  double clearance(const Pose2& pose) const;
  /// True when the footprint swept from a to b (linear in x, y; shortest-angle yaw) touches an
  /// obstacle anywhere, including at a and b. No collision between samples can be missed.
  bool motionInCollision(const Pose2& a, const Pose2& b) const;

  const Bounds& bounds() const;
  /// The footprint used (robot frame). Empty for a point robot.
  const Polygon& footprint() const;
  /// Max vertex distance of the footprint from the reference point (0 for a point robot).
  double circumscribedRadius() const;
  /// Radius of the largest reference-centred disc inside the footprint.
  double inscribedRadius() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wmrnav
