// B-spline smoothing of a collision-free polyline, verified with the robot's real footprint
// (paper section 3.2: A*'s corners cannot be followed by a robot of real size, a B-spline can).
//
// Pipeline (details in BSplineSmoother.cpp):
//  0. Cusps: the input is split where its direction of travel changes (a motion whose
//     displacement points against the yaw is driven backwards: lattice planners with reversing
//     and Reeds-Shepp paths look like that). Only when every translation of the input is
//     along or against its yaw (within 0.35 rad); a geometric SE2 planner's path, whose yaw is
//     interpolated independently of the motion, counts as driven forwards throughout. Each stretch is smoothed alone, a backwards one
//     with yaw = tangent + pi; they meet at the cusp poses, with the input's own turn on the
//     spot there if it has one. A turn on the spot wider than endTurnThreshold at the very
//     start or end of the input is kept too. Steps 1-5 are per stretch.
//  1. Vertices: consecutive duplicates and collinear runs (within collinearTolerance) dropped;
//     optionally a greedy shortcut first (straight translations keeping >= 2 cm clearance,
//     each decided exactly by CollisionWorld::sweptHullClearance).
//  2. Control points = those vertices, plus one control point at headingDistance along the start
//     yaw (after the start) and one against the goal yaw (before the goal), so the clamped curve
//     leaves the start and reaches the goal with exactly those headings. Knots: clamped uniform
//     (eq. 26).
//  3. Verification, per knot span, continuous (no sampling gaps), and of the returned poses as
//     a consumer reads them (consecutive poses joined linearly in x, y and yaw): conservative
//     advancement along the curve. The pose is (P(t), tangent heading). From the derivative
//     control points (convex hull property) the span gives |P''| <= amax, |P'''| <= jmax and
//     |P'| >= vmin > 0 (distance from the origin to the hull of the first-derivative control
//     points), hence a turn-rate bound omega on [tc, tc + d] (|P''| / |P'| and
//     |P' x P''| / |P'|^2). Every footprint point then moves at most
//     D(d) = (|P'(tc)| + R omega) d + amax d^2 / 2 (R = circumscribed radius), along the curve
//     and along the chords between samples in that interval alike. One FCL clearance query c
//     at tc thus certifies everything up to D(d) = c; the output samples (<= sampleStep apart)
//     are placed so that every chord lies inside a certified interval (finer near obstacles).
//     Where that first-order step is short (the curve runs close beside an obstacle) a
//     second-order certificate is tried: over [tc, tc + H] every footprint vertex stays within
//     delta(H) = H^2 / 8 max |vertex acceleration| (+ the chords' sagitta R dtheta^2 / 8) of its
//     chord, so one CollisionWorld::sweptHullClearance(pose(tc), pose(tc + H)) > delta(H)
//     certifies the whole interval (a straight span in one query, however small its clearance).
//     A span collides (conservatively) when a clearance is <= 2 mm (kGrazeClearance: closer
//     passes would take thousands of steps per metre; the repair pulls them towards the input),
//     a probe ahead (taken when the clearance drops below 2 cm) is that close, vmin = 0
//     (possible cusp), or after 20000 samples. The planning bounds are covered by the convex
//     hull property: all control points of the span inside the bounds.
//  4. Repair by local control: the corner vertices whose control points govern a colliding
//     span get k - 1 extra control points on each adjacent leg, at distances shrinking by
//     repairShrink per round, which pulls that piece of the curve towards the polyline; start
//     and goal heading points move closer. Only spans whose control points or knots changed
//     are checked again. Up to maxRepairIterations rounds.
//  5. Fallback (counted in fallbackStretches): the path is split at the corner still blamed
//     and smoothed as separate clamped pieces that end / begin exactly at that vertex, joined
//     by a turn on the spot there (checked with motionInCollision). If that turn collides, or
//     an end point is blamed, the input path between the neighbouring vertices is spliced in
//     instead (the input's own motion: linear x, y, shortest-angle yaw, checked with
//     motionInCollision), with turns on the spot at both seams; a colliding seam widens the
//     stretch by one vertex. If the input itself collides where it is needed, the input is
//     returned with valid = false: the smoother never returns a path it has not proven free.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "wmrnav/core/Angle.h"
#include "wmrnav/geometry/BSpline.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class CollisionWorld;

struct BSplineSmootherOptions {
  /// Spline order k (degree k - 1). 3 (the paper) gives continuous tangent (C^1), 4 continuous
  /// curvature (C^2). 3 <= k <= BSpline::kMaxOrder.
  int order = 3;
  /// A vertex is dropped when it lies within this distance [m] of the chord spanning its run.
  double collinearTolerance = 1e-6;
  /// Greedy shortcutting of the vertices before smoothing (each shortcut a straight translation
  /// along its own heading that keeps >= 2 cm clearance, one exact swept-hull query each).
  bool shortcut = false;
  /// Leave the start along start.yaw / arrive along goal.yaw (extra control points).
  bool honourStartYaw = true;
  bool honourGoalYaw = true;
  /// A turn on the spot the input makes at its very start or end by more than this [rad] is
  /// kept as a turn on the spot (the curve then leaves / arrives along the input's first / last
  /// move); smaller ones are absorbed by the curve, which then leaves / arrives along the yaw.
  /// Default 2 pi / 3: beyond that, a curve leaving along the start yaw (or arriving along the
  /// goal yaw) must make a near U-turn right there (sampled curvature in the hundreds of 1/m on
  /// warehouse queries), where a differential drive simply turns on the spot; below it the
  /// curve honours the yaw, as the paper's smoother and the pipeline's tuned tracker expect
  /// (the shipped scenes' A* paths leave and arrive 72 deg off their yaws). pi / 4 suits short
  /// paths with wide end turns, such as A*'s out of one parking bay into the next, where
  /// honouring the yaw with the curve swings out by a loop as long as the path itself;
  /// infinity always honours it with the curve.
  double endTurnThreshold = 2.0 * kPi / 3.0;
  /// Distance [m] of the heading control points from start / goal, capped at half the first /
  /// last leg and kept inside the planning bounds.
  double headingDistance = 1.0;
  /// Output spacing [m]: consecutive output positions are at most this far apart (<= 0.05).
  double sampleStep = 0.05;
  /// Repair rounds before falling back to the input path.
  int maxRepairIterations = 8;
  /// Factor (0, 1) by which the repair control points move towards their corner each round.
  double repairShrink = 0.4;
  /// Curvature limit [1/m] (e.g. 1 / minimum turning radius). A differential drive turns on the
  /// spot, so the default is none; when exceeded the result is still returned (it is
  /// collision-free) and curvatureLimitExceeded is set: the smoother reports, the caller
  /// decides (e.g. order 4, which rounds corners more, or a planner with turning constraints).
  double curvatureLimit = std::numeric_limits<double>::infinity();
};

struct SmoothingResult {
  /// Dense path: start to goal, consecutive positions <= sampleStep apart. On spline pieces
  /// yaw = tangent heading; on fallback stretches the input's poses, interpolated; at seams a
  /// turn on the spot (two poses with the same position).
  std::vector<Pose2> path;
  /// The curve when a single spline covers the whole path (no fallback, no cusp; turns on the
  /// spot at the very ends allowed); empty otherwise.
  BSpline spline;
  /// Every spline piece in path order (one without fallbacks and cusps).
  std::vector<BSpline> pieces;
  /// Per piece: +1 driven forwards (yaw = tangent heading), -1 backwards (yaw = tangent + pi).
  std::vector<int> pieceDirections;
  /// Corner tightenings (one per vertex per repair round).
  int repairs = 0;
  /// Repair rounds run (over all pieces).
  int repairRounds = 0;
  /// Input stretches spliced in because no smoothing of them verified.
  int fallbackStretches = 0;
  /// Stretches of one direction of travel the input was split into at its cusps (1 for a
  /// path without reversing), and how many of them are driven backwards.
  int gearStretches = 0;
  int reverseStretches = 0;
  /// Max |curvature| of the spline pieces (sampled: 33 points per knot span), 0 without.
  double maxCurvature = 0.0;
  bool curvatureLimitExceeded = false;
  /// Wall-clock time of smooth() [s].
  double timeSeconds = 0.0;
  /// The returned path is proven collision-free (continuous check) and within bounds. False
  /// only when the input itself collides where a fallback needed it; path is then the input.
  bool valid = false;
  /// Control points after collinear removal / shortcut (the vertices the spline was built on).
  std::size_t vertices = 0;
  /// FCL queries (clearance and probes) made by the curve verification (diagnostics,
  /// benchmarks); input stretches and seams checked for a fallback are not counted.
  std::size_t clearanceQueries = 0;
  /// Arc length of the returned path [m].
  double length = 0.0;
};

class BSplineSmoother {
 public:
  /// @throws InvalidArgument for options outside their documented domains.
  explicit BSplineSmoother(BSplineSmootherOptions options = {});

  const BSplineSmootherOptions& options() const { return options_; }

  /// Smooths `raw` (vertices of a collision-free path; the first is the start, the last the
  /// goal) against `world`. An input of fewer than two distinct positions is returned as is.
  /// @throws InvalidArgument for an empty or non-finite input.
  SmoothingResult smooth(const std::vector<Pose2>& raw, const CollisionWorld& world) const;

  /// Collinear-run removal alone: indices of the kept vertices of `raw` (first and last always
  /// kept, consecutive duplicates dropped).
  static std::vector<std::size_t> removeCollinear(const std::vector<Pose2>& raw, double tolerance);

 private:
  BSplineSmootherOptions options_;
};

}  // namespace wmrnav
