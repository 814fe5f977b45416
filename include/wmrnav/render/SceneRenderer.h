// Draws a Scene (occupancy grid, polygon obstacles, bounds, axes, scale bar, title) into a PNG,
// plus overlay layers for planners, smoothers and trackers (paths, footprints, expanded cells).
//
// Coordinates: every draw call takes world coordinates in metres (REP-103, y up); the renderer
// maps them to pixels with y pointing up in the picture. Line widths and marker radii are in
// pixels so that figures read the same at any map scale. Cairo stays behind a pimpl.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "wmrnav/scene/Bounds.h"
#include "wmrnav/scene/Polygon.h"
#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav {

/// Straight (non-premultiplied) RGBA, each channel in [0, 1].
struct Colour {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;

  constexpr Colour() = default;
  constexpr Colour(double r_, double g_, double b_, double a_ = 1.0) : r(r_), g(g_), b(b_), a(a_) {}
  /// 0xRRGGBB.
  static constexpr Colour hex(std::uint32_t rgb, double alpha = 1.0) {
    return {((rgb >> 16) & 0xFF) / 255.0, ((rgb >> 8) & 0xFF) / 255.0, (rgb & 0xFF) / 255.0, alpha};
  }
  constexpr Colour withAlpha(double alpha) const { return {r, g, b, alpha}; }
};

/// Default palette (colour-blind-friendly Okabe–Ito hues for overlays).
namespace palette {
inline constexpr Colour kFree = Colour::hex(0xFFFFFF);
inline constexpr Colour kOccupied = Colour::hex(0x262626);
inline constexpr Colour kUnknown = Colour::hex(0xA0A0A0);
inline constexpr Colour kObstacle = Colour::hex(0x404040);
inline constexpr Colour kOutOfBounds = Colour::hex(0xECECEC);
inline constexpr Colour kFrame = Colour::hex(0x000000);
inline constexpr Colour kStart = Colour::hex(0x009E73);     ///< green
inline constexpr Colour kGoal = Colour::hex(0xD55E00);      ///< vermilion
inline constexpr Colour kPath = Colour::hex(0x0072B2);      ///< blue: raw / A* path
inline constexpr Colour kSmoothed = Colour::hex(0xE69F00);  ///< orange: B-spline
inline constexpr Colour kTracked = Colour::hex(0xCC79A7);   ///< purple: executed trajectory
inline constexpr Colour kExpanded = Colour::hex(0x56B4E9);  ///< sky blue: search expansions
inline constexpr Colour kFootprint = Colour::hex(0x0072B2);
inline constexpr Colour kCollision = Colour::hex(0xE00000);
}  // namespace palette

struct RenderOptions {
  /// Longest side of the whole image in pixels; the other side follows the scene's aspect.
  int maxSide = 1200;
  /// When both are > 0 the image has exactly this size and the scene is fitted and centred.
  int width = 0, height = 0;
  /// Title drawn above the plot; empty = the scene's name.
  std::string title;
  bool drawAxes = true;      ///< ticks and labels along the bottom and left edges
  bool drawScaleBar = true;  ///< scale bar in metres below the plot
  bool drawTitle = true;
};

/// One line of the legend.
struct LegendEntry {
  enum class Style { Line, Dashed, Fill, Marker };
  std::string label;
  Colour colour;
  Style style = Style::Line;
};

/// Frees cairo's process-wide caches (toy font faces, scaled fonts, patterns) that every render
/// fills. Call once at process exit when no SceneRenderer is alive (the CLI and the tests do), so
/// leak checkers see only real leaks. Not thread-safe; renderers may be used again afterwards.
void releaseRenderCaches();

class SceneRenderer {
 public:
  /// Lays out the picture for the scene and draws the background layers: out-of-bounds tint,
  /// occupancy grid (free white, occupied dark, unknown grey), polygon obstacles, bounds frame,
  /// axes, scale bar and title. Throws InvalidArgument when there is nothing to fit (no bounds,
  /// grid or obstacles) or the requested size is not positive.
  explicit SceneRenderer(const Scene& scene, const RenderOptions& options = {});
  ~SceneRenderer();
  SceneRenderer(SceneRenderer&&) noexcept;
  SceneRenderer& operator=(SceneRenderer&&) noexcept;
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  int width() const;
  int height() const;
  /// World region shown in the plot area (scene bounds ∪ grid ∪ obstacles).
  const Bounds& view() const;
  double pixelsPerMetre() const;
  /// World point → pixel coordinates (x right, y down from the image's top-left corner).
  Eigen::Vector2d toPixel(const Eigen::Vector2d& world) const;
  Eigen::Vector2d toWorld(const Eigen::Vector2d& pixel) const;

  /// Robot footprint (robot frame) placed at pose: filled with fillAlpha, outlined opaque.
  /// A point robot (empty polygon) is drawn as a small disc.
  void drawFootprint(const Polygon& robotFrame, const Pose2& pose, const Colour& colour,
                     double fillAlpha = 0.3);
  /// Polyline through the positions of the poses / points.
  void drawPath(const std::vector<Pose2>& path, const Colour& colour, double widthPx = 2.0,
                bool dashed = false);
  void drawPath(const std::vector<Eigen::Vector2d>& points, const Colour& colour,
                double widthPx = 2.0, bool dashed = false);
  /// Axis-aligned squares of side `size` metres centred on each point, filled as one shape with
  /// uniform alpha (overlaps do not darken), e.g. A*'s expanded cells.
  void drawCells(const std::vector<Eigen::Vector2d>& centres, double size, const Colour& colour,
                 double alpha = 0.25);
  /// The area swept by the footprint along the poses: the union of every `every`-th footprint
  /// (and the last) filled with uniform alpha, plus faint outlines of those footprints.
  void drawSweptOutline(const Polygon& robotFrame, const std::vector<Pose2>& poses,
                        const Colour& colour, int every = 1, double alpha = 0.2);
  /// Heading arrow from pose.position() along pose.yaw; lengthM <= 0 picks 4 % of the view.
  void drawArrow(const Pose2& pose, const Colour& colour, double lengthM = 0.0,
                 double widthPx = 2.0);
  /// Text with its baseline starting at a world point.
  void drawText(const Eigen::Vector2d& world, const std::string& text, const Colour& colour,
                double sizePx = 14.0);
  /// The scene's start and goal (if set): robot footprint, heading arrow and a label.
  void drawStartGoal();
  /// Boxed legend in the top-right corner of the plot area.
  void drawLegend(const std::vector<LegendEntry>& entries);

  /// Throws wmrnav::Error naming the file when it cannot be written.
  void writePng(const std::string& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wmrnav
