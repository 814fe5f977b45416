// The headings of the (cell, heading) lattice (HeadingLatticeSearch): lattice step and yaw per
// heading index, the turn between neighbouring headings and the cells each step passes through.
#pragma once

#include <utility>
#include <vector>

namespace wmrnav {

/// The lattice headings: 8 (the 8 neighbours, 45 deg apart), 16 (plus the knight moves (2, 1),
/// (1, 2), ...) or 32 (plus (4, 1), (4, 3), ...). Heading h steps by (dx(h), dy(h)) and its yaw is
/// atan2(dy, dx), so the robot always heads along its move; the turn steps are therefore uneven
/// (16: 26.6 / 18.4 deg; 32: 14.0 / 12.5 / 10.3 / 8.1 deg). Index 2k of 16 is direction k of
/// griddir, index 2k of 32 is heading k of 16.
class HeadingSet {
 public:
  explicit HeadingSet(int n = 16);  ///< throws InvalidArgument unless n is 8, 16 or 32
  int size() const { return n_; }
  int dx(int h) const { return dx_[h]; }
  int dy(int h) const { return dy_[h]; }
  double yaw(int h) const { return yaw_[h]; }  ///< in (-pi, pi]
  double length(int h) const { return len_[h]; }
  int next(int h) const { return h + 1 == n_ ? 0 : h + 1; }
  int prev(int h) const { return h == 0 ? n_ - 1 : h - 1; }
  /// Rotation from h to next(h) [rad].
  double turnAngle(int h) const { return turn_[h]; }
  /// The headings just clockwise (lo) and counter-clockwise (hi) of yaw; lo == hi when yaw is a
  /// lattice heading (within 1e-9 rad).
  void bracket(double yaw, int& lo, int& hi) const;
  /// Cells (relative to the start cell) whose closed squares the move of heading h meets in a
  /// segment of positive length, both ends included: every point of the move lies in one of
  /// them, so it is within half a cell diagonal of that cell's centre.
  const std::vector<std::pair<int, int>>& passedCells(int h) const { return passed_[h]; }

 private:
  int n_ = 0;
  int dx_[32] = {}, dy_[32] = {};
  double yaw_[32] = {}, len_[32] = {}, turn_[32] = {};
  std::vector<std::pair<int, int>> passed_[32];
};

}  // namespace wmrnav
