// A dense reference path for tracking: poses with an arc-length table, discrete curvature,
// windowed projection (monotone progress with a hint) and look-ahead by arc length.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include "wmrnav/geometry/Path.h"
#include "wmrnav/scene/Pose2.h"

namespace wmrnav {

class ReferencePath {
 public:
  /// Closest point of the path to a query point.
  struct Projection {
    double s = 0.0;          ///< arc length of the foot point [m]
    double lateral = 0.0;    ///< signed cross-track offset of the query, left of the path > 0 [m]
    double distance = 0.0;   ///< |query - foot point| [m]
    Pose2 pose;              ///< foot point, yaw interpolated between the samples
    double curvature = 0.0;  ///< curvature at s [1/m], CCW > 0
    std::size_t segment = 0;
  };

  /// Takes the poses as the path (their yaw is the path heading; the smoother's samples carry
  /// tangent yaws). Consecutive samples closer than 1e-9 m are merged (the later yaw is kept).
  /// Throws InvalidArgument for non-finite poses or fewer than two distinct positions.
  explicit ReferencePath(std::vector<Pose2> poses);
  /// Positions only: yaw = direction of travel (segment tangent, central at inner samples);
  /// the last sample takes `finalYaw` when finite, else the last segment's direction.
  static ReferencePath fromPoints(const std::vector<Eigen::Vector2d>& points,
                                  double finalYaw = std::numeric_limits<double>::quiet_NaN());

  /// False for fromPoints() paths: their yaws are made up from the travel direction, so they
  /// carry no heading (no gear, no rotation in place) of their own; see splitAtCusps.
  bool hasHeadings() const { return hasHeadings_; }
  double length() const { return s_.back(); }
  std::size_t size() const { return poses_.size(); }
  const std::vector<Pose2>& poses() const { return poses_; }
  /// Direction of travel of each segment (geometry/Path.h: kForward / kBackward), decoded from
  /// the poses' yaws as the smoother and the planner mean them. The trackers drive forwards;
  /// a reference with kBackward segments (a lattice path with reversing) is theirs to refuse.
  const std::vector<int>& directions() const { return directions_; }
  bool reverses() const;
  const Pose2& front() const { return poses_.front(); }
  const Pose2& back() const { return poses_.back(); }
  /// Arc length at sample i.
  double arcLength(std::size_t i) const { return s_.at(i); }
  /// Discrete curvature at sample i: turning angle of the polyline / mean adjacent length.
  double curvatureAt(std::size_t i) const { return kappa_.at(i); }

  /// Pose at arc length s (clamped to [0, length()]); position linear, yaw shortest-angle.
  Pose2 sample(double s) const;
  /// As sample(), but beyond the ends the path continues straight along the end yaw, so a
  /// look-ahead target keeps its distance while the robot approaches the goal.
  Pose2 sampleExtended(double s) const;
  /// Curvature at s (linear between samples, clamped to the ends).
  double curvature(double s) const;
  /// Largest |curvature| over [s0, s1].
  double maxAbsCurvature(double s0, double s1) const;

  /// Global closest point (all segments).
  Projection project(const Eigen::Vector2d& p) const;
  /// Closest point among segments overlapping [hint - back, hint + ahead]: with the previous
  /// progress as hint this follows the robot monotonically and ignores other, nearby parts of
  /// the path (loops, S-curves). O(segments in the window).
  Projection project(const Eigen::Vector2d& p, double hint, double ahead, double back = 0.25) const;

 private:
  std::size_t segmentAt(double s) const;  // i with s_[i] <= s < s_[i+1], clamped
  Projection projectRange(const Eigen::Vector2d& p, std::size_t i0, std::size_t i1) const;

  std::vector<int> directions_;
  std::vector<Pose2> poses_;
  std::vector<double> s_;
  std::vector<double> kappa_;
  bool hasHeadings_ = true;
};

/// One gear of a path: the stretch between two cusps (changes of direction), driven forwards
/// (gear +1) or backwards (gear -1). A reverse leg's poses carry yaw + pi, so a tracker follows it
/// as a forward path with the robot's yaw flipped and the sign of v changed (the virtual forward
/// vehicle: same position, same yaw rate, opposite heading and speed).
struct GearLeg {
  std::shared_ptr<const ReferencePath> path;
  int gear = 1;
  double s0 = 0.0;  ///< arc length of the leg's start on the whole path [m]
};

/// A corner for splitAtCusps: the chords over kCornerArc before and after a sample differ by more
/// than kCornerAngle (a sustained curvature above ~kCornerAngle / kCornerArc = 10 1/m, or a kink).
constexpr double kCornerAngle = 0.3;  // [rad]
constexpr double kCornerArc = 0.03;   // [m]

/// Splits at cusps and at corners (a rotation in place of a lattice path, which the path stores
/// as one sample, or a kink of the spline no tracker can follow at speed; the leg after a corner
/// starts with a turn on the spot, see Controller). A path segment is reversed where its direction
/// of travel points against the sample yaws (the robot's heading: the planner's and the smoother's
/// poses carry it); segments whose yaw is nearly perpendicular to the travel (rotation in place,
/// |cos| < 0.3) keep the previous gear. A path without cusps, or without headings (fromPoints: a
/// polyline whose corners the tracker rounds, as the navigation loop's string-pulled paths), gives
/// one forward leg that shares `path` (no copy).
std::vector<GearLeg> splitAtCusps(const std::shared_ptr<const ReferencePath>& path);

}  // namespace wmrnav
