#include "wmrnav/collision/CollisionWorld.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "wmrnav/collision/ConvexDecomposition.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/scene/ConvexHull.h"

namespace wmrnav {
namespace {

using Vec2 = Eigen::Vector2d;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A CollisionObject whose world AABB we set ourselves: exact bounds of the transformed shape
// rather than FCL's bounding-sphere box for rotated objects.
class BoxedObject : public fcl::CollisionObjectd {
 public:
  using fcl::CollisionObjectd::CollisionObjectd;
  void setAabb(const fcl::AABBd& box) { aabb = box; }
};

fcl::AABBd aabbOf(const Bounds& b) {
  return fcl::AABBd(fcl::Vector3d(b.xmin, b.ymin, 0.0), fcl::Vector3d(b.xmax, b.ymax, 0.0));
}

fcl::Transform3d planarTransform(double x, double y, double yaw) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = Eigen::AngleAxisd(yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
  tf.translation() = fcl::Vector3d(x, y, 0.0);
  return tf;
}

// A convex piece as an FCL shape plus the transform placing it in its parent frame: a Box
// when the piece is a rectangle (cheapest support function), else a flat Convex.
struct Shape {
  std::shared_ptr<fcl::CollisionGeometryd> geom;
  fcl::Transform3d local = fcl::Transform3d::Identity();
};

bool isRectangle(const Polygon& p) {
  if (p.size() != 4) return false;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2 e0 = p[(i + 1) % 4] - p[i], e1 = p[(i + 2) % 4] - p[(i + 1) % 4];
    // Exact right angles only (up to rounding of the inputs): a Box must equal the polygon.
    if (std::abs(e0.dot(e1)) > 1e-14 * e0.squaredNorm() + 1e-14 * e1.squaredNorm()) return false;
  }
  return true;
}

Shape makeShape(const Polygon& piece) {
  Shape s;
  if (isRectangle(piece)) {
    const Vec2 e0 = piece[1] - piece[0], e1 = piece[2] - piece[1];
    const Vec2 c = 0.5 * (piece[0] + piece[2]);
    s.geom = std::make_shared<fcl::Boxd>(e0.norm(), e1.norm(), 0.0);
    s.local = planarTransform(c.x(), c.y(), std::atan2(e0.y(), e0.x()));
    return s;
  }
  auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
  const int n = static_cast<int>(piece.size());
  for (const auto& p : piece.vertices()) verts->emplace_back(p.x(), p.y(), 0.0);
  // Two faces, top (CCW seen from +z) and bottom, make the flat mesh watertight for FCL.
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);
  for (int i = 0; i < n; ++i) faces->push_back(i);
  faces->push_back(n);
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  s.geom = std::make_shared<fcl::Convexd>(verts, 2, faces);
  return s;
}

// Narrow phase: GJK distance between two shapes, 0 when they overlap.
double shapeDistance(const fcl::CollisionGeometryd* g1, const fcl::Transform3d& t1,
                     const fcl::CollisionGeometryd* g2, const fcl::Transform3d& t2) {
  fcl::DistanceRequestd request(false, false, 0.0, 0.0, CollisionWorld::kGjkTolerance,
                                fcl::GST_INDEP);
  fcl::DistanceResultd result;
  const double d = fcl::distance(g1, t1, g2, t2, request, result);
  return d > 0.0 ? d : 0.0;
}

struct FootPiece {
  Shape shape;
  std::vector<Vec2> vertices;  // robot frame, for exact world AABBs
};

// Per-query view of one footprint piece at a pose.
struct PlacedPiece {
  const fcl::CollisionGeometryd* geom;
  fcl::Transform3d tf;
  fcl::AABBd box;
};

struct CollideData {
  const PlacedPiece* piece;
  bool hit = false;
};

bool collideCallback(fcl::CollisionObjectd* obstacle, fcl::CollisionObjectd* /*query*/,
                     void* data) {
  auto* d = static_cast<CollideData*>(data);
  const double dist = shapeDistance(obstacle->collisionGeometry().get(), obstacle->getTransform(),
                                    d->piece->geom, d->piece->tf);
  if (dist <= CollisionWorld::kContactEpsilon) d->hit = true;
  return d->hit;
}

struct DistanceData {
  const PlacedPiece* piece;
  double best;  // running minimum, starts at the caller's upper bound
};

bool distanceCallback(fcl::CollisionObjectd* obstacle, fcl::CollisionObjectd* /*query*/, void* data,
                      double& minDist) {
  auto* d = static_cast<DistanceData*>(data);
  // The broad phase only prunes with minDist after a first leaf; skip far leaves cheaply.
  if (obstacle->getAABB().distance(d->piece->box) < d->best) {
    const double dist = shapeDistance(obstacle->collisionGeometry().get(), obstacle->getTransform(),
                                      d->piece->geom, d->piece->tf);
    d->best = std::min(d->best, dist);
  }
  minDist = d->best;
  return d->best <= CollisionWorld::kContactEpsilon;
}

// Scratch query object, one per thread. The broad phase needs a CollisionObject only for its
// AABB; the shape itself travels in the callback data.
BoxedObject& scratchQuery() {
  thread_local BoxedObject query(std::make_shared<fcl::Boxd>(0.0, 0.0, 0.0));
  return query;
}

// Convex hull of pts, counter-clockwise; collinear points give the two extremes.
void convexHull2(std::vector<Vec2>& pts, std::vector<Vec2>& hull) {
  convexHullInto(pts, hull);
  if (hull.size() < 3 && pts.size() >= 3) hull = {pts.front(), pts.back()};
}

// A flat fcl::Convex of kSize vertices whose coordinates are rewritten per query, so that the
// swept-hull query does not build (and validate) a new FCL mesh each time (~5 us). Safe because
// the prism topology never changes and, with <= 32 vertices, FCL's GJK support function scans
// the vertex array directly (no precomputed data depends on the coordinates); hulls with fewer
// vertices are padded by repeating their first vertex. One per thread.
struct HullBuffer {
  static constexpr std::size_t kSize = 32;
  std::shared_ptr<std::vector<fcl::Vector3d>> verts;
  std::unique_ptr<fcl::Convexd> convex;
  HullBuffer() : verts(std::make_shared<std::vector<fcl::Vector3d>>(kSize)) {
    for (std::size_t i = 0; i < kSize; ++i)
      (*verts)[i] =
          fcl::Vector3d(std::cos(2.0 * M_PI * i / kSize), std::sin(2.0 * M_PI * i / kSize), 0.0);
    auto faces = std::make_shared<std::vector<int>>();
    const int n = static_cast<int>(kSize);
    faces->push_back(n);
    for (int i = 0; i < n; ++i) faces->push_back(i);
    faces->push_back(n);
    for (int i = n - 1; i >= 0; --i) faces->push_back(i);
    convex = std::make_unique<fcl::Convexd>(verts, 2, faces);
  }
  const fcl::Convexd* set(const std::vector<Vec2>& hull) {
    for (std::size_t i = 0; i < kSize; ++i) {
      const Vec2& p = hull[i < hull.size() ? i : 0];
      (*verts)[i] = fcl::Vector3d(p.x(), p.y(), 0.0);
    }
    return convex.get();
  }
};
static_assert(HullBuffer::kSize <= 32, "FCL walks vertex neighbours above 32 vertices");

HullBuffer& hullBuffer() {
  thread_local HullBuffer b;
  return b;
}

void checkPose(const Pose2& p, const char* what) {
  if (!p.isFinite())
    throw InvalidArgument(std::string("CollisionWorld::") + what + ": non-finite pose (" +
                          std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                          std::to_string(p.yaw) + ")");
}

}  // namespace

struct CollisionWorld::Impl {
  Bounds bounds;
  Polygon footprint;
  double circumscribed = 0.0, inscribed = 0.0;
  std::vector<FootPiece> foot;
  std::vector<Shape> obstacleShapes;
  std::vector<std::unique_ptr<BoxedObject>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  // Grid edge: with outsideBlocked, everything outside [gx0, gx1] x [gy0, gy1] is an obstacle.
  bool outsideBlocked = false;
  Bounds gridBox;

  void addObstacle(const Shape& s, const Bounds& worldBox) {
    obstacleShapes.push_back(s);
    auto obj = std::make_unique<BoxedObject>(s.geom, s.local);
    obj->setAabb(aabbOf(worldBox));
    objects.push_back(std::move(obj));
  }

  void placePieces(const Pose2& pose, std::vector<PlacedPiece>& out) const {
    const fcl::Transform3d tf = planarTransform(pose.x, pose.y, pose.yaw);
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    out.clear();
    for (const auto& fp : foot) {
      Bounds b;
      for (const auto& v : fp.vertices)
        b.expand(pose.x + c * v.x() - s * v.y(), pose.y + s * v.x() + c * v.y());
      out.push_back({fp.shape.geom.get(), tf * fp.shape.local, aabbOf(b)});
    }
  }

  // Signed margin of the footprint inside the open grid rectangle (<= 0: reaches outside).
  double gridEdgeMargin(const Pose2& pose) const {
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    auto margin = [&](double x, double y) {
      return std::min(std::min(x - gridBox.xmin, gridBox.xmax - x),
                      std::min(y - gridBox.ymin, gridBox.ymax - y));
    };
    if (footprint.empty()) return margin(pose.x, pose.y);
    double m = kInf;
    for (const auto& v : footprint.vertices())
      m = std::min(m, margin(pose.x + c * v.x() - s * v.y(), pose.y + s * v.x() + c * v.y()));
    return m;
  }

  bool collides(const Pose2& pose) const {
    if (outsideBlocked && gridEdgeMargin(pose) <= kContactEpsilon) return true;
    if (objects.empty()) return false;
    thread_local std::vector<PlacedPiece> placed;
    placePieces(pose, placed);
    BoxedObject& query = scratchQuery();
    for (const auto& p : placed) {
      // Grown by the contact epsilon: shapes that far apart still count as touching.
      fcl::AABBd grownBox = p.box;
      grownBox.min_ -= fcl::Vector3d::Constant(kContactEpsilon);
      grownBox.max_ += fcl::Vector3d::Constant(kContactEpsilon);
      query.setAabb(grownBox);
      CollideData data{&p};
      manager.collide(&query, &data, collideCallback);
      if (data.hit) return true;
    }
    return false;
  }

  // Distance from the obstacles to hull(piece at a, piece at b), minimised over the pieces.
  double hullDistance(const Pose2& a, const Pose2& b, double bound) const {
    double best = bound;
    if (outsideBlocked)  // a convex set's margin in a rectangle is its vertices' minimum
      best = std::min(best, std::max(0.0, std::min(gridEdgeMargin(a), gridEdgeMargin(b))));
    if (best <= kContactEpsilon || objects.empty()) return best;
    const double ca = std::cos(a.yaw), sa = std::sin(a.yaw);
    const double cb = std::cos(b.yaw), sb = std::sin(b.yaw);
    thread_local std::vector<Vec2> pts, hull;
    for (const auto& fp : foot) {
      pts.clear();
      for (const auto& v : fp.vertices) {
        pts.emplace_back(a.x + ca * v.x() - sa * v.y(), a.y + sa * v.x() + ca * v.y());
        pts.emplace_back(b.x + cb * v.x() - sb * v.y(), b.y + sb * v.x() + cb * v.y());
      }
      convexHull2(pts, hull);
      Bounds box;
      for (const Vec2& p : hull) box.expand(p.x(), p.y());
      const fcl::CollisionGeometryd* geom;
      fcl::Transform3d local = fcl::Transform3d::Identity();
      Shape owned;  // only for hulls larger than the reusable buffer (rare)
      if (hull.size() <= 2) {
        // A point or a segment (point robot): a flat box along it.
        const Vec2 d = hull.back() - hull.front(), c = 0.5 * (hull.front() + hull.back());
        owned.geom = std::make_shared<fcl::Boxd>(d.norm(), 0.0, 0.0);
        local = planarTransform(c.x(), c.y(), std::atan2(d.y(), d.x()));
        geom = owned.geom.get();
      } else if (hull.size() <= HullBuffer::kSize) {
        geom = hullBuffer().set(hull);
      } else {
        owned = makeShape(Polygon(hull));
        local = owned.local;
        geom = owned.geom.get();
      }
      best = pieceDistance({geom, local, aabbOf(box)}, best);
      if (best <= kContactEpsilon) return 0.0;
    }
    return best;
  }

  // True when a turn in place by dTheta about a's position certainly clears the obstacles in
  // motionInCollision's sense. Each footprint point moves on an arc that leaves its chord by at
  // most R (1 - cos(delta / 2)) over a sub-arc of angle delta, so the piece's sweep over the
  // sub-arc lies in hull(piece at both ends) dilated by that bulge. If every sub-arc's hull clears
  // the obstacles by more than the bulge plus twice the advancement's grazing resolution
  // (R |dTheta| / kMaxAdvanceSteps), every clearance the advancement would visit exceeds the
  // latter, so it would end within kMaxAdvanceSteps / 2 steps and return free: the same verdict
  // from 1-7 hull queries instead of one distance query per advancement step. Sub-arcs are
  // halved twice at most. A sub-arc end in collision is a pose on the motion's interpolation in
  // collision, which the advancement cannot pass (it would report a collision): +1. Returns
  // -1 = free, +1 = collides, 0 = undecided (the caller runs the advancement).
  int turnByHulls(const Pose2& a, double dTheta) const {
    const double R = circumscribed;
    const double graze = 2.0 * R * std::abs(dTheta) / CollisionWorld::kMaxAdvanceSteps;
    struct Arc {
      double t0, t1;
      int level;
    };
    Arc stack[4];
    int n = 0;
    stack[n++] = {0.0, 1.0, 0};
    while (n > 0) {
      const Arc arc = stack[--n];
      const double delta = std::abs(dTheta) * (arc.t1 - arc.t0);
      const double need = R * (1.0 - std::cos(0.5 * delta)) + graze + 2.0 * kContactEpsilon;
      const Pose2 p(a.x, a.y, a.yaw + dTheta * arc.t0), q(a.x, a.y, a.yaw + dTheta * arc.t1);
      if (hullDistance(p, q, 2.0 * need) > need) continue;
      if (arc.level >= 2) return 0;
      const double mid = 0.5 * (arc.t0 + arc.t1);
      if (collides(Pose2(a.x, a.y, a.yaw + dTheta * mid))) return 1;
      stack[n++] = {mid, arc.t1, arc.level + 1};
      stack[n++] = {arc.t0, mid, arc.level + 1};
    }
    return -1;
  }

  // min(best, distance from the obstacles to one placed piece), pruned by the broad phase.
  double pieceDistance(const PlacedPiece& p, double best) const {
    BoxedObject& query = scratchQuery();
    query.setAabb(p.box);
    DistanceData data{&p, best};
    manager.distance(&query, &data, distanceCallback);
    return data.best;
  }

  double distance(const Pose2& pose, double bound) const {
    double best = bound;
    if (outsideBlocked) best = std::min(best, std::max(0.0, gridEdgeMargin(pose)));
    if (best <= kContactEpsilon || objects.empty()) return best;
    thread_local std::vector<PlacedPiece> placed;
    placePieces(pose, placed);
    for (const auto& p : placed) {
      best = pieceDistance(p, best);
      if (best <= kContactEpsilon) return 0.0;
    }
    return best;
  }
};

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.bounds = scene.bounds;
  m.footprint = scene.robot.footprint;

  // Footprint pieces (robot frame).
  if (m.footprint.empty()) {
    m.foot.push_back({{std::make_shared<fcl::Boxd>(0.0, 0.0, 0.0)}, {Vec2::Zero()}});
  } else {
    if (const auto why = m.footprint.invalidReason(); !why.empty())
      throw GeometryError("CollisionWorld: invalid robot footprint: " + why);
    m.footprint.normalise();
    m.circumscribed = m.footprint.circumscribedRadius();
    m.inscribed = m.footprint.inscribedRadius();
    for (const auto& piece : convexDecomposition(m.footprint))
      m.foot.push_back({makeShape(piece), piece.vertices()});
  }

  // Polygon obstacles.
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Polygon& poly = scene.obstacles[i];
    if (const auto why = poly.invalidReason(); !why.empty())
      throw GeometryError("CollisionWorld: obstacle " + std::to_string(i) + ": " + why);
    for (const auto& piece : convexDecomposition(poly))
      m.addObstacle(makeShape(piece), piece.bounds());
  }

  // Grid: blocked cells as merged boxes; beyond-the-edge handled in gridEdgeMargin().
  if (scene.grid) {
    const OccupancyGrid& g = *scene.grid;
    const double r = g.resolution();
    const Vec2 o = g.origin();
    for (const CellRect& c : blockedRectangles(g)) {
      const Bounds b(o.x() + c.x0 * r, o.y() + c.y0 * r, o.x() + c.x1 * r, o.y() + c.y1 * r);
      Shape s;
      s.geom = std::make_shared<fcl::Boxd>(b.width(), b.height(), 0.0);
      s.local = planarTransform(0.5 * (b.xmin + b.xmax), 0.5 * (b.ymin + b.ymax), 0.0);
      m.addObstacle(s, b);
    }
    m.outsideBlocked = g.unknownIsOccupied();
    m.gridBox = g.bounds();
  }

  std::vector<fcl::CollisionObjectd*> raw;
  raw.reserve(m.objects.size());
  for (auto& o : m.objects) raw.push_back(o.get());
  if (!raw.empty()) m.manager.registerObjects(raw);
  m.manager.setup();
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

bool CollisionWorld::inCollision(const Pose2& pose) const {
  checkPose(pose, "inCollision");
  return impl_->collides(pose);
}

bool CollisionWorld::isValid(const Pose2& pose) const {
  checkPose(pose, "isValid");
  return impl_->bounds.contains(pose.x, pose.y) && !impl_->collides(pose);
}

double CollisionWorld::clearance(const Pose2& pose) const { return clearance(pose, kInf); }

double CollisionWorld::clearance(const Pose2& pose, double maxDistance) const {
  checkPose(pose, "clearance");
  if (std::isnan(maxDistance)) throw InvalidArgument("CollisionWorld::clearance: NaN bound");
  const double d = impl_->distance(pose, std::max(0.0, maxDistance));
  return d <= kContactEpsilon ? 0.0 : d;
}

bool CollisionWorld::motionInCollision(const Pose2& a, const Pose2& b) const {
  checkPose(a, "motionInCollision");
  checkPose(b, "motionInCollision");
  if (impl_->collides(a) || impl_->collides(b)) return true;
  const double dTheta = angleDiff(b.yaw, a.yaw);
  // A pure translation sweeps each convex footprint piece over exactly the hull of its two
  // placements: one exact query instead of many advancement steps along a wall.
  if (dTheta == 0.0) return impl_->hullDistance(a, b, 2.0 * kContactEpsilon) <= kContactEpsilon;
  // A turn in place: sub-arc hulls decide most turns in a few queries (turnByHulls).
  if (a.x == b.x && a.y == b.y) {
    const int v = impl_->turnByHulls(a, dTheta);
    if (v != 0) return v > 0;
  }
  // Upper bound on any footprint point's speed with respect to the motion parameter.
  const double speed = std::hypot(b.x - a.x, b.y - a.y) + impl_->circumscribed * std::abs(dTheta);
  if (!(speed > 0.0)) return false;
  double t = 0.0;
  for (int step = 0; step < kMaxAdvanceSteps; ++step) {
    const Pose2 p = interpolate(a, b, t);
    const double remaining = speed * (1.0 - t);
    const double c = impl_->distance(p, remaining);
    // Reach before contact: with the distance capped at `remaining`, a tiny remaining sweep
    // (or a tiny motion) would otherwise read as contact.
    if (c >= remaining) return false;  // nothing reachable before b, and b is free
    if (c <= kContactEpsilon) return true;
    t += c / speed;
    if (t >= 1.0) return false;
  }
  return true;  // grazing too closely to resolve: conservatively a collision
}

double CollisionWorld::sweptHullClearance(const Pose2& a, const Pose2& b,
                                          double maxDistance) const {
  checkPose(a, "sweptHullClearance");
  checkPose(b, "sweptHullClearance");
  if (std::isnan(maxDistance))
    throw InvalidArgument("CollisionWorld::sweptHullClearance: NaN bound");
  const double d = impl_->hullDistance(a, b, std::max(0.0, maxDistance));
  return d <= kContactEpsilon ? 0.0 : d;
}

const Bounds& CollisionWorld::bounds() const { return impl_->bounds; }
const Polygon& CollisionWorld::footprint() const { return impl_->footprint; }
double CollisionWorld::circumscribedRadius() const { return impl_->circumscribed; }
double CollisionWorld::inscribedRadius() const { return impl_->inscribed; }
std::size_t CollisionWorld::obstacleShapeCount() const { return impl_->objects.size(); }
std::size_t CollisionWorld::footprintPieceCount() const { return impl_->foot.size(); }

}  // namespace wmrnav
