// Proves a B-spline curve free of collision for the robot's footprint, continuously (no
// sampling gaps), and returns dense poses whose linear interpolation is proven free too.
//
// The pose along the curve is (P(t), tangent heading + flip). Per knot span, conservative
// advancement: from the derivative control points (convex hull property) the span gives
// |P''| <= amax, |P'''| <= jmax and |P'| >= vmin > 0, hence a turn-rate bound omega, so every
// footprint point moves at most D(d) = (|P'(tc)| + R omega) d + amax d^2 / 2 over [tc, tc + d]
// (R = circumscribed radius), along the curve and along the chords between samples alike. One
// FCL clearance c at tc certifies everything up to D(d) = c. Where that step is short (the
// curve runs close beside an obstacle) a second-order certificate is tried: over [tc, tc + H]
// every footprint vertex stays within H^2 / 8 max |vertex acceleration| (+ the chord sagitta)
// of its chord, so one CollisionWorld::sweptHullClearance above that deviation certifies the
// interval in one query. A span is rejected (conservatively, as colliding) when a clearance is
// <= kGrazeClearance, a probe ahead is that close, vmin = 0 (possible cusp), a control point
// of the span lies outside the planning bounds, or after kMaxSamplesPerSpan samples.
#pragma once

#include <cstddef>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/geometry/BSpline.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class CurveCertifier {
 public:
  /// Output samples may not turn by more than this between neighbours [rad]: keeps the dense
  /// path readable for trackers and renderers even in tight corners.
  static constexpr double kMaxSampleTurn = 0.1;
  /// Samples per span before it counts as grazing an obstacle (like
  /// CollisionWorld::kMaxAdvanceSteps).
  static constexpr int kMaxSamplesPerSpan = 20000;
  /// Clearance [m] at or below which the curve counts as touching. Far above the collision
  /// world's contact epsilon on purpose: advancement along a tangential contact takes steps
  /// proportional to the clearance (thousands of queries per metre at 1 mm), and a curve that
  /// passes a shelf 2 mm away has cut the corner anyway. Conservative, never unsafe.
  static constexpr double kGrazeClearance = 2e-3;
  /// Below this clearance [m] the advancement probes ahead ...
  static constexpr double kProbeClearance = 0.02;
  /// ... at this many times the certified step.
  static constexpr double kProbeFactor = 16.0;

  /// One span's (or curve's) verdict: free, and the samples (span: from its start, excluding
  /// its end; curve: start to end, both included). Empty samples when not free.
  struct Certificate {
    bool free = false;
    std::vector<Pose2> samples;
    std::size_t queries = 0;  ///< collision queries spent
  };

  /// sampleStep [m]: the largest distance any footprint point moves between output samples.
  /// flip = pi for a curve driven backwards (the robot's yaw is the tangent + flip).
  /// margin [m] >= 0: certify the footprint buffered by it (the curve keeps more than margin +
  /// kGrazeClearance from every obstacle); 0 = the footprint itself.
  CurveCertifier(const CollisionWorld& world, double sampleStep, double flip = 0.0,
                 double margin = 0.0);

  double margin() const { return margin_; }

  /// Certifies knot span mu (order - 1 <= mu < number of control points) of s.
  Certificate certifySpan(const BSpline& s, int mu) const;
  /// Certifies the whole curve, span by span; stops at the first span not proven free.
  Certificate certify(const BSpline& s) const;

 private:
  /// The buffered footprint's clearance / swept-hull clearance (world's minus margin_).
  double clearance(const Pose2& p, double maxDistance) const;
  double hullClearance(const Pose2& a, const Pose2& b, double maxDistance) const;

  const CollisionWorld& world_;
  double sampleStep_;
  double flip_;
  double margin_;
  double R_;
};

}  // namespace wmrnav
