// B-spline smoother, the assembly step: split at cusps (GearSplitter), per stretch reduce the
// vertices (VertexReduction), fit and certify the pieces (PieceFitter.h), splice the input
// where nothing else verifies, join the stretches. See BSplineSmoother.h for the pipeline.
#include "wmrnav/smoothing/BSplineSmoother.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "PieceFitter.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/collision/PathClearance.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/smoothing/GearSplitter.h"
#include "wmrnav/smoothing/VertexReduction.h"

namespace wmrnav {
namespace {

using namespace smoothing_detail;

void validateOptions(const BSplineSmootherOptions& o) {
  auto bad = [](const std::string& what) { throw InvalidArgument("BSplineSmoother: " + what); };
  if (o.order < 3 || o.order > BSpline::kMaxOrder)
    bad("order " + std::to_string(o.order) + " outside [3, " + std::to_string(BSpline::kMaxOrder) +
        "]");
  if (!(o.collinearTolerance >= 0.0) || !std::isfinite(o.collinearTolerance))
    bad("collinearTolerance must be finite and >= 0");
  if (!(o.headingDistance > 0.0) || !std::isfinite(o.headingDistance))
    bad("headingDistance must be finite and > 0");
  if (!(o.sampleStep > 0.0) || !(o.sampleStep <= 0.05)) bad("sampleStep must be in (0, 0.05]");
  if (o.maxRepairIterations < 0) bad("maxRepairIterations must be >= 0");
  if (!(o.endTurnThreshold >= 0.0)) bad("endTurnThreshold must be >= 0 (infinity = never)");
  if (!(o.repairShrink > 0.0 && o.repairShrink < 1.0)) bad("repairShrink must be in (0, 1)");
  if (!(o.curvatureLimit > 0.0)) bad("curvatureLimit must be > 0 (infinity = none)");
  if (!(o.keepClearance >= 0.0 && o.keepClearance <= 1.0)) bad("keepClearance must be in [0, 1]");
  if (!(o.keepClearanceCap >= 0.0) || !std::isfinite(o.keepClearanceCap))
    bad("keepClearanceCap must be finite and >= 0");
}

/// Fallback stretch of vertex indices [lo, hi]: lo == hi is a turn on the spot at that vertex,
/// otherwise the input path between the two vertices.
struct Interval {
  int lo, hi;
};

void addInterval(std::vector<Interval>& iv, Interval n) {
  iv.push_back(n);
  std::sort(iv.begin(), iv.end(), [](const Interval& x, const Interval& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  });
  std::vector<Interval> m;
  for (const Interval& x : iv) {
    if (!m.empty() && x.lo <= m.back().hi)  // overlapping or sharing a vertex
      m.back().hi = std::max(m.back().hi, x.hi);
    else
      m.push_back(x);
  }
  iv.swap(m);
}

double pathLen(const std::vector<Pose2>& p) {
  double L = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i)
    L += std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
  return L;
}

}  // namespace

BSplineSmoother::BSplineSmoother(BSplineSmootherOptions options) : options_(options) {
  validateOptions(options_);
}

namespace {

/// One stretch driven in a single direction (flip = pi: backwards): vertices, shortcut, pieces
/// with repair, fallbacks, assembly. Sets everything but length, time and curvature. Shortcuts,
/// pieces and seam turns keep `margin` [m] (the input's own motion is spliced in as it is).
SmoothingResult smoothStretch(const BSplineSmootherOptions& options, const std::vector<Pose2>& raw,
                              const CollisionWorld& world, double flip, double margin) {
  SmoothingResult out;
  std::vector<std::size_t> verts = removeCollinear(raw, options.collinearTolerance);
  if (verts.size() < 2) {
    out.path = raw;
    out.valid = true;
    for (const Pose2& p : raw) out.valid = out.valid && world.isValid(p);
    for (std::size_t i = 0; out.valid && i + 1 < raw.size(); ++i)
      out.valid = !world.motionInCollision(raw[i], raw[i + 1]);
    return out;
  }
  if (options.shortcut && verts.size() > 2)
    verts = shortcutVertices(raw, verts, world, flip, margin + kShortcutClearance);
  out.vertices = verts.size();

  PieceFitter eng(options, world, raw, verts, flip, margin);
  const int m = eng.lastVertex();
  std::vector<Interval> intervals;
  std::map<std::pair<int, int>, PieceResult> pieces;  // solved pieces by vertex range
  auto invalidInput = [&]() {
    out = SmoothingResult{};
    out.path = raw;
    out.valid = false;
    out.vertices = verts.size();
    return out;
  };

  for (;;) {
    // Pieces are the gaps between the fallback intervals.
    std::vector<std::pair<int, int>> ranges;
    int cur = 0;
    for (const Interval& iv : intervals) {
      if (iv.lo > cur) ranges.emplace_back(cur, iv.lo);
      cur = iv.hi;
    }
    if (cur < m) ranges.emplace_back(cur, m);
    bool changed = false;
    for (const auto& r : ranges) {
      auto it = pieces.find(r);
      if (it == pieces.end()) it = pieces.emplace(r, eng.solvePiece(r.first, r.second)).first;
      const PieceResult& pr = it->second;
      if (pr.ok) continue;
      for (int v : pr.badOwners) {
        if (v == r.first)
          addInterval(intervals, {v, std::min(v + 1, r.second)});
        else if (v == r.second)
          addInterval(intervals, {std::max(v - 1, r.first), v});
        else
          addInterval(intervals, {v, v});
      }
      changed = true;
    }
    if (changed) continue;
    // All pieces verified: check the fallback stretches and their seams.
    auto pieceEndYaw = [&](int b) {  // heading at which the piece ending at vertex b arrives
      for (const auto& r : ranges)
        if (r.second == b) return pieces.at(r).samples.back().yaw;
      return 0.0;
    };
    auto pieceStartYaw = [&](int a) {
      for (const auto& r : ranges)
        if (r.first == a) return pieces.at(r).samples.front().yaw;
      return 0.0;
    };
    const auto& W = eng.verts();
    for (const Interval& iv : intervals) {
      if (iv.lo == iv.hi) {
        const Eigen::Vector2d p = raw[W[iv.lo]].position();
        if (!eng.spotTurnFree(p, pieceEndYaw(iv.lo), pieceStartYaw(iv.hi))) {
          addInterval(intervals, {iv.lo - 1, iv.hi + 1});  // interior vertex: both exist
          changed = true;
          break;
        }
        continue;
      }
      for (std::size_t i = W[iv.lo]; i < W[iv.hi]; ++i)
        if (!eng.rawSegmentFree(i)) return invalidInput();
      if (iv.lo > 0 &&
          !eng.spotTurnFree(raw[W[iv.lo]].position(), pieceEndYaw(iv.lo), raw[W[iv.lo]].yaw)) {
        addInterval(intervals, {iv.lo - 1, iv.hi});
        changed = true;
        break;
      }
      if (iv.hi < m &&
          !eng.spotTurnFree(raw[W[iv.hi]].position(), raw[W[iv.hi]].yaw, pieceStartYaw(iv.hi))) {
        addInterval(intervals, {iv.lo, iv.hi + 1});
        changed = true;
        break;
      }
    }
    if (changed) continue;

    // Assemble: pieces and stretches in order.
    std::size_t ii = 0, ri = 0;
    int at = 0;
    auto appendPoses = [&](const std::vector<Pose2>& v) {
      out.path.insert(out.path.end(), v.begin(), v.end());
    };
    auto samePose = [](const Pose2& a, const Pose2& b) {
      return a.x == b.x && a.y == b.y && a.yaw == b.yaw;
    };
    while (at < m || (ii < intervals.size() && intervals[ii].lo == at)) {
      if (ii < intervals.size() && intervals[ii].lo == at) {
        const Interval& iv = intervals[ii++];
        if (iv.lo < iv.hi) {
          ++out.fallbackStretches;
          for (std::size_t i = W[iv.lo]; i < W[iv.hi]; ++i) {
            const Pose2 &a = raw[i], &b = raw[i + 1];
            const double L = std::hypot(b.x - a.x, b.y - a.y);
            const int n = std::max(1, static_cast<int>(std::ceil(L / options.sampleStep)));
            for (int j = 0; j < n; ++j) out.path.push_back(interpolate(a, b, double(j) / n));
          }
          // The stretch's last input pose; a following piece starts with a turn on the spot.
          out.path.push_back(raw[W[iv.hi]]);
        } else {
          ++out.fallbackStretches;  // a turn on the spot: the pieces' end poses meet here
        }
        at = iv.hi;
        if (at >= m) break;
        continue;
      }
      const auto& r = ranges[ri++];
      const PieceResult& pr = pieces.at(r);
      appendPoses(pr.samples);
      out.pieces.push_back(pr.spline);
      at = r.second;
    }
    // Seams where nothing turns leave identical neighbours; drop them.
    out.path.erase(std::unique(out.path.begin(), out.path.end(), samePose), out.path.end());
    for (const auto& kv : pieces) {
      out.repairs += kv.second.repairs;
      out.repairRounds += kv.second.rounds;
      out.clearanceQueries += kv.second.queries;
    }
    break;
  }
  out.valid = true;
  return out;
}

}  // namespace

SmoothingResult BSplineSmoother::smooth(const std::vector<Pose2>& input,
                                        const CollisionWorld& world) const {
  const auto tStart = std::chrono::steady_clock::now();
  if (input.empty()) throw InvalidArgument("BSplineSmoother::smooth: empty path");
  for (std::size_t i = 0; i < input.size(); ++i)
    if (!input[i].isFinite())
      throw InvalidArgument("BSplineSmoother::smooth: pose " + std::to_string(i) + " of " +
                            std::to_string(input.size()) + " is not finite");
  // Step 0: the rest smooths (and, where nothing smooth verifies, splices in) this path.
  std::vector<Pose2> raw = input;
  const int falseCusps = options_.driveFalseCuspsForwards ? driveFalseCuspsForwards(raw, world) : 0;
  // Split at cusps (changes of the direction of travel): each stretch is smoothed on its own,
  // backwards ones with the robot's yaw = tangent + pi, and they meet at the cusp, where the
  // robot stops (and turns on the spot if the input does; that turn is the input's own).
  const std::vector<GearStretch> stretches = splitAtCusps(raw, options_.endTurnThreshold);
  // The clearance to keep: a fraction of the input's own, capped (queries capped accordingly).
  double inputClearance = std::numeric_limits<double>::quiet_NaN(), margin = 0.0;
  if (options_.keepClearance > 0.0) {
    const double cap = options_.keepClearanceCap;
    inputClearance = pathClearance(raw, world, cap / options_.keepClearance);
    margin = std::min(options_.keepClearance * inputClearance, cap);
  }
  SmoothingResult out;
  if (stretches.size() == 1) {
    out = smoothStretch(options_, raw, world, stretches[0].gear < 0 ? kPi : 0.0, margin);
    out.pieceDirections.assign(out.pieces.size(), stretches[0].gear);
    out.gearStretches = out.valid ? 1 : 0;
    out.reverseStretches = stretches[0].gear < 0 ? 1 : 0;
  } else {
    out.valid = true;
    for (const GearStretch& st : stretches) {
      const std::vector<Pose2> sub(raw.begin() + static_cast<long>(st.lo),
                                   raw.begin() + static_cast<long>(st.hi) + 1);
      SmoothingResult r;
      if (st.gear == 0) {  // the input's turn on the spot at a cusp
        r.path = sub;
        r.valid = true;
        for (std::size_t i = 0; r.valid && i + 1 < sub.size(); ++i)
          r.valid = !world.motionInCollision(sub[i], sub[i + 1]);
      } else {
        r = smoothStretch(options_, sub, world, st.gear < 0 ? kPi : 0.0, margin);
        ++out.gearStretches;
        if (st.gear < 0) ++out.reverseStretches;
      }
      if (!r.valid) {  // the input collides where it is needed: return it, as for one stretch
        out = SmoothingResult{};
        out.path = input;
        out.vertices = removeCollinear(raw, options_.collinearTolerance).size();
        out.length = pathLen(out.path);
        out.inputClearance = inputClearance;
        out.timeSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - tStart).count();
        return out;
      }
      const bool joint = !out.path.empty() && out.path.back().x == r.path.front().x &&
                         out.path.back().y == r.path.front().y &&
                         out.path.back().yaw == r.path.front().yaw;
      out.path.insert(out.path.end(), r.path.begin() + (joint ? 1 : 0), r.path.end());
      out.pieces.insert(out.pieces.end(), r.pieces.begin(), r.pieces.end());
      out.pieceDirections.insert(out.pieceDirections.end(), r.pieces.size(), st.gear);
      out.repairs += r.repairs;
      out.repairRounds += r.repairRounds;
      out.fallbackStretches += r.fallbackStretches;
      out.vertices += r.vertices;
      out.clearanceQueries += r.clearanceQueries;
    }
  }
  if (out.valid && out.pieces.size() == 1 && out.fallbackStretches == 0)
    out.spline = out.pieces.front();
  for (const BSpline& s : out.pieces) {
    for (int mu : s.spans()) {
      const double a = s.knots()[mu], b = s.knots()[mu + 1];
      for (int j = 0; j <= kCurvatureSamples; ++j)
        out.maxCurvature =
            std::max(out.maxCurvature, std::abs(s.curvature(a + (b - a) * j / kCurvatureSamples)));
    }
  }
  out.falseCuspsDrivenForwards = falseCusps;
  if (!out.valid) out.path = input;  // the contract: the input itself when it collides
  out.curvatureLimitExceeded = out.maxCurvature > options_.curvatureLimit;
  out.length = pathLen(out.path);
  out.inputClearance = inputClearance;
  out.clearanceMargin = out.valid ? margin : 0.0;
  out.timeSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - tStart).count();
  return out;
}

}  // namespace wmrnav
