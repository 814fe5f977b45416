#include "wmrnav/grid/HeadingSet.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {

HeadingSet::HeadingSet(int n) : n_(n) {
  if (n != 8 && n != 16 && n != 32)
    throw InvalidArgument("HeadingSet: headings must be 8, 16 or 32, got " + std::to_string(n));
  // First quadrant, counter-clockwise from +x; the other quadrants are rotations by 90 deg.
  static const int q8[2][2] = {{1, 0}, {1, 1}};
  static const int q16[4][2] = {{1, 0}, {2, 1}, {1, 1}, {1, 2}};
  static const int q32[8][2] = {{1, 0}, {4, 1}, {2, 1}, {4, 3}, {1, 1}, {3, 4}, {1, 2}, {1, 4}};
  const int perQuadrant = n / 4;
  for (int h = 0; h < n; ++h) {
    const int k = h % perQuadrant;
    int x = n == 8 ? q8[k][0] : n == 16 ? q16[k][0] : q32[k][0];
    int y = n == 8 ? q8[k][1] : n == 16 ? q16[k][1] : q32[k][1];
    for (int r = 0; r < h / perQuadrant; ++r) {
      const int t = x;
      x = -y;
      y = t;
    }
    dx_[h] = x;
    dy_[h] = y;
    yaw_[h] = wrapAngle(std::atan2(double(y), double(x)));
    len_[h] = std::hypot(double(x), double(y));
    // Squares [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5] met by the segment (0,0)-(x,y) over a
    // parameter interval of positive length (Liang-Barsky clipping).
    for (int j = std::min(0, y); j <= std::max(0, y); ++j)
      for (int i = std::min(0, x); i <= std::max(0, x); ++i) {
        double t0 = 0.0, t1 = 1.0;
        auto clip = [&](double p, double q) {  // p t <= q
          if (p == 0.0) return q >= 0.0;
          const double t = q / p;
          if (p < 0.0)
            t0 = std::max(t0, t);
          else
            t1 = std::min(t1, t);
          return true;
        };
        const bool in =
            clip(-x, 0.5 - i) && clip(x, i + 0.5) && clip(-y, 0.5 - j) && clip(y, j + 0.5);
        if (in && t1 - t0 > 1e-9) passed_[h].push_back({i, j});
      }
  }
  for (int h = 0; h < n; ++h) turn_[h] = std::abs(angleDiff(yaw_[next(h)], yaw_[h]));
}

void HeadingSet::bracket(double yaw, int& lo, int& hi) const {
  for (int h = 0; h < n_; ++h) {
    const double d = angleDiff(yaw, yaw_[h]);  // CCW from h to yaw
    if (std::abs(d) < 1e-9) {
      lo = hi = h;
      return;
    }
    if (d > 0.0 && d < turn_[h]) {
      lo = h;
      hi = next(h);
      return;
    }
  }
  lo = hi = 0;  // unreachable for finite yaw
}

}  // namespace wmrnav
