// B-spline smoothing of a collision-free polyline, verified with the robot's real footprint
// (paper section 3.2: A*'s corners cannot be followed by a robot of real size, a B-spline can;
// control points from the vertices, clamped uniform knots, eq. 26).
//
// Contract: smooth() returns a path that is proven collision-free for the footprint along its
// whole length (continuous check, not samples), or the input with valid = false when the input
// itself collides; never an unverified path. Its steps, each usable alone, in the manner of
// og::PathSimplifier:
//   0. driveFalseCuspsForwards (GearSplitter.h): a lattice's turn round, reverse, turn round
//      again where the positions have no cusp is driven forwards (checked);
//   1. splitAtCusps (GearSplitter.h): one stretch per direction of travel (geometry/Path.h);
//   2. removeCollinear, shortcutVertices (VertexReduction.h): the control polygon;
//   3. fit + repair each piece (src/smoothing/PieceFitter.h: local repair of colliding
//      spans), each span certified by CurveCertifier (collision/CurveCertifier.h: conservative
//      advancement along the curve with FCL clearance queries);
//   4. fall back where nothing verifies: split at the blamed corner (turn on the spot there) or
//      splice in the input's own motion; join the stretches at their cusps.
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
  /// along its own heading that keeps >= 2 cm more than the kept clearance below, one exact
  /// swept-hull query each).
  bool shortcut = false;
  /// Keep clearance (issue 12): a path planned away from the walls must not be pulled back to
  /// grazing them. Shortcuts, the fitted curve and its seams keep the footprint more than
  /// min(keepClearance x c, keepClearanceCap) from every obstacle, c = the input's own minimum
  /// footprint clearance along its whole motion (pathClearance, collision/PathClearance.h);
  /// certified with the footprint buffered by that margin. Where nothing smooth keeps it, the
  /// input's own motion is spliced in (it has c). In [0, 1]; 0 = off (the curve only keeps
  /// CurveCertifier::kGrazeClearance, as before issue 12). SmoothingResult::clearanceMargin
  /// reports the margin used.
  double keepClearance = 0.9;
  /// Cap [m] of the kept clearance (>= 0): beyond it the curve may cut corners freely.
  double keepClearanceCap = 0.3;
  /// Step 0 (GearSplitter.h, driveFalseCuspsForwards): drive a backward run forwards where the
  /// input turns round on the spot into it and out of it without a cusp in its positions.
  /// Counted in SmoothingResult::falseCuspsDrivenForwards. False keeps the input's gears.
  bool driveFalseCuspsForwards = true;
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
  /// Backward runs of the input driven forwards instead (step 0; they had no cusp).
  int falseCuspsDrivenForwards = 0;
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
  /// The input's minimum footprint clearance [m] (pathClearance, capped at keepClearanceCap /
  /// keepClearance); NaN when keepClearance = 0 (not computed).
  double inputClearance = std::numeric_limits<double>::quiet_NaN();
  /// The clearance margin [m] the smoothing kept (min(keepClearance x inputClearance, cap); 0
  /// when off): every shortcut, curve piece and seam turn was certified with the footprint
  /// buffered by it.
  double clearanceMargin = 0.0;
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

 private:
  BSplineSmootherOptions options_;
};

}  // namespace wmrnav
