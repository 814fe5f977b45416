#include "wmrnav/render/SceneRenderer.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

// Cairo image surfaces are limited to 32767 pixels a side.
constexpr int kMaxSurfaceSide = 32767;

// Largest 1/2/5 x 10^k not above x (x > 0).
double niceFloor(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x * (1.0 + 1e-9)) return m * p;
  return p;
}

// Tick label with as many decimals as the step needs; never prints "-0".
std::string tickLabel(double v, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  if (std::abs(v) < step * 1e-6) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::uint32_t argb(const Colour& c) {
  auto ch = [](double v) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
  };
  return 0xFF000000u | (ch(c.r) << 16) | (ch(c.g) << 8) | ch(c.b);
}

}  // namespace

struct SceneRenderer::Impl {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  int w = 0, h = 0;
  double scale = 1.0;  // UI scale of fonts, margins and ticks relative to a 1200 px image
  Bounds view;
  double ppm = 1.0;
  double x0 = 0.0, y0 = 0.0;  // pixel position of the view's top-left corner (xmin, ymax)
  // What drawStartGoal needs; the renderer does not keep the whole scene.
  Polygon footprint;
  std::optional<Pose2> start, goal;

  ~Impl() {
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }

  Eigen::Vector2d px(double x, double y) const {
    return {x0 + (x - view.xmin) * ppm, y0 + (view.ymax - y) * ppm};
  }
  Eigen::Vector2d px(const Eigen::Vector2d& p) const { return px(p.x(), p.y()); }
  double plotW() const { return view.width() * ppm; }
  double plotH() const { return view.height() * ppm; }

  void setColour(const Colour& c, double alpha) {
    cairo_set_source_rgba(cr, c.r, c.g, c.b, std::clamp(alpha, 0.0, 1.0));
  }
  void setColour(const Colour& c) { setColour(c, c.a); }
  // Overlays are clipped to the plot area so nothing spills over the axes.
  void beginPlot() {
    cairo_save(cr);
    cairo_rectangle(cr, x0, y0, plotW(), plotH());
    cairo_clip(cr);
  }
  void endPlot() { cairo_restore(cr); }

  void font(double sizePx, bool bold = false) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, sizePx);
  }
  double textWidth(const std::string& s) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    return e.x_advance;
  }
  void polygonPath(const Polygon& world) {
    for (std::size_t i = 0; i < world.size(); ++i) {
      const auto p = px(world[i]);
      if (i == 0)
        cairo_move_to(cr, p.x(), p.y());
      else
        cairo_line_to(cr, p.x(), p.y());
    }
    cairo_close_path(cr);
  }
  // Polyline with breaks at non-finite points.
  void polylinePath(const std::vector<Eigen::Vector2d>& pts) {
    bool pen = false;
    for (const auto& q : pts) {
      if (!q.allFinite()) {
        pen = false;
        continue;
      }
      const auto p = px(q);
      if (pen)
        cairo_line_to(cr, p.x(), p.y());
      else
        cairo_move_to(cr, p.x(), p.y());
      pen = true;
    }
  }

  void layout(const RenderOptions& o);
  void drawGrid(const OccupancyGrid& g);
  void drawAxes();
  void drawScaleBar();
};

void SceneRenderer::Impl::layout(const RenderOptions& o) {
  const bool exact = o.width > 0 && o.height > 0;
  if (!exact && o.maxSide <= 0)
    throw InvalidArgument("SceneRenderer: maxSide must be positive, got " +
                          std::to_string(o.maxSide));
  const int longest = exact ? std::max(o.width, o.height) : o.maxSide;
  if (longest > kMaxSurfaceSide)
    throw InvalidArgument("SceneRenderer: image side " + std::to_string(longest) + " exceeds " +
                          std::to_string(kMaxSurfaceSide));
  scale = std::clamp(longest / 1200.0, 0.75, 3.0);  // keeps small images legible
  const double left = (o.drawAxes ? 64.0 : 16.0) * scale;
  const double right = 24.0 * scale;
  const double top = (o.drawTitle ? 40.0 : 16.0) * scale;
  const double bottom = ((o.drawAxes ? 26.0 : 10.0) + (o.drawScaleBar ? 24.0 : 0.0)) * scale;
  const double vw = view.width(), vh = view.height();
  if (exact) {
    w = o.width;
    h = o.height;
    const double aw = w - left - right, ah = h - top - bottom;
    if (aw < 1.0 || ah < 1.0)
      throw InvalidArgument("SceneRenderer: image " + std::to_string(w) + "x" + std::to_string(h) +
                            " too small for the margins");
    ppm = std::min(aw / vw, ah / vh);
    x0 = left + 0.5 * (aw - vw * ppm);
    y0 = top + 0.5 * (ah - vh * ppm);
    return;
  }
  const double side = o.maxSide;
  if (side - left - right < 1.0 || side - top - bottom < 1.0)
    throw InvalidArgument("SceneRenderer: maxSide " + std::to_string(o.maxSide) +
                          " too small for the margins");
  // Wide scenes take the full width; tall ones the full height.
  ppm = (side - left - right) / vw;
  if (vh * ppm + top + bottom > side) ppm = (side - top - bottom) / vh;
  w = std::min(o.maxSide, static_cast<int>(std::ceil(vw * ppm + left + right - 1e-6)));
  h = std::min(o.maxSide, static_cast<int>(std::ceil(vh * ppm + top + bottom - 1e-6)));
  x0 = left;
  y0 = top;
}

void SceneRenderer::Impl::drawGrid(const OccupancyGrid& g) {
  if (g.width() <= 0 || g.height() <= 0) return;
  // Grids finer than the picture are reduced by blocks (occupied wins over unknown over free)
  // so that one-cell walls survive the downscaling; this also keeps huge grids within cairo's
  // surface limit.
  const int kFit = static_cast<int>(
      std::ceil(std::max(g.width(), g.height()) / static_cast<double>(kMaxSurfaceSide)));
  const int kPx = static_cast<int>(std::floor(1.0 / (g.resolution() * ppm)));
  const int k = std::max({1, kFit, kPx});
  const int iw = (g.width() + k - 1) / k, ih = (g.height() + k - 1) / k;
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, iw, ih);
  if (cairo_surface_status(img) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(img);
    throw Error("SceneRenderer: cannot allocate a " + std::to_string(iw) + "x" +
                std::to_string(ih) + " grid image");
  }
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  const std::uint32_t cFree = argb(palette::kFree), cOcc = argb(palette::kOccupied),
                      cUnk = argb(palette::kUnknown);
  const auto& cells = g.data();
  for (int iy = 0; iy < ih; ++iy) {
    // Image row 0 is the top, i.e. the highest cy (y up).
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(ih - 1 - iy) *
                                                            static_cast<std::size_t>(stride));
    if (k == 1) {
      const std::uint8_t* src = cells.data() + g.index(0, iy);
      for (int ix = 0; ix < iw; ++ix) {
        const auto s = static_cast<CellState>(src[ix]);
        row[ix] = s == CellState::Free ? cFree : s == CellState::Occupied ? cOcc : cUnk;
      }
      continue;
    }
    for (int ix = 0; ix < iw; ++ix) {
      int worst = 0;  // 0 free, 1 unknown, 2 occupied
      for (int cy = iy * k; cy < std::min(g.height(), (iy + 1) * k); ++cy)
        for (int cx = ix * k; cx < std::min(g.width(), (ix + 1) * k); ++cx) {
          const auto s = g.at(cx, cy);
          worst = std::max(worst, s == CellState::Occupied ? 2 : s == CellState::Unknown ? 1 : 0);
        }
      row[ix] = worst == 2 ? cOcc : worst == 1 ? cUnk : cFree;
    }
  }
  cairo_surface_mark_dirty(img);

  const double cell = g.resolution() * k;
  const auto tl = px(g.origin().x(), g.origin().y() + ih * cell);
  beginPlot();
  cairo_translate(cr, tl.x(), tl.y());
  cairo_scale(cr, cell * ppm, cell * ppm);
  cairo_set_source_surface(cr, img, 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0.0, 0.0, iw, ih);
  cairo_fill(cr);
  endPlot();
  cairo_surface_destroy(img);
}

void SceneRenderer::Impl::drawAxes() {
  const double step = niceFloor(std::max(view.width(), view.height()) / 8.0);
  const double tick = 5.0 * scale;
  font(12.0 * scale);
  setColour(palette::kFrame);
  cairo_set_line_width(cr, 1.0);
  const double bottomY = y0 + plotH();
  for (double v = std::ceil(view.xmin / step - 1e-9) * step; v <= view.xmax + 1e-9 * step;
       v += step) {
    const double x = px(v, view.ymin).x();
    cairo_move_to(cr, x, bottomY);
    cairo_line_to(cr, x, bottomY + tick);
    cairo_stroke(cr);
    const auto s = tickLabel(v, step);
    cairo_move_to(cr, x - 0.5 * textWidth(s), bottomY + tick + 13.0 * scale);
    cairo_show_text(cr, s.c_str());
  }
  for (double v = std::ceil(view.ymin / step - 1e-9) * step; v <= view.ymax + 1e-9 * step;
       v += step) {
    const double y = px(view.xmin, v).y();
    cairo_move_to(cr, x0, y);
    cairo_line_to(cr, x0 - tick, y);
    cairo_stroke(cr);
    const auto s = tickLabel(v, step);
    cairo_move_to(cr, x0 - tick - 3.0 * scale - textWidth(s), y + 4.0 * scale);
    cairo_show_text(cr, s.c_str());
  }
}

void SceneRenderer::Impl::drawScaleBar() {
  const double len = niceFloor(view.width() / 5.0);
  const double barPx = len * ppm;
  const double y = y0 + plotH() + 40.0 * scale;
  const double xr = x0 + plotW(), xl = xr - barPx;
  setColour(palette::kFrame);
  cairo_rectangle(cr, xl, y - 3.0 * scale, barPx, 4.0 * scale);
  cairo_fill(cr);
  cairo_set_line_width(cr, 1.0);
  for (double x : {xl, xr}) {
    cairo_move_to(cr, x, y - 7.0 * scale);
    cairo_line_to(cr, x, y + 3.0 * scale);
    cairo_stroke(cr);
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g m", len);
  font(12.0 * scale);
  cairo_move_to(cr, xl - 6.0 * scale - textWidth(buf), y + 3.0 * scale);
  cairo_show_text(cr, buf);
}

SceneRenderer::SceneRenderer(const Scene& scene, const RenderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.view = scene.bounds;
  if (scene.grid) m.view.expand(scene.grid->bounds());
  for (const auto& o : scene.obstacles) m.view.expand(o.bounds());
  if (m.view.empty() || !std::isfinite(m.view.xmin) || !std::isfinite(m.view.xmax) ||
      !std::isfinite(m.view.ymin) || !std::isfinite(m.view.ymax))
    throw InvalidArgument("SceneRenderer: scene '" + scene.name +
                          "' has no finite bounds, grid or obstacles to draw");
  // A degenerate (zero-width) view still gets a visible extent.
  const double pad = std::max({m.view.width(), m.view.height(), 1.0}) * 0.01;
  if (m.view.width() <= 0.0) {
    m.view.xmin -= pad;
    m.view.xmax += pad;
  }
  if (m.view.height() <= 0.0) {
    m.view.ymin -= pad;
    m.view.ymax += pad;
  }
  m.footprint = scene.robot.footprint;
  m.start = scene.start;
  m.goal = scene.goal;
  m.layout(options);

  m.surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, m.w, m.h);
  m.cr = cairo_create(m.surface);
  if (cairo_status(m.cr) != CAIRO_STATUS_SUCCESS)
    throw Error("SceneRenderer: cannot create a " + std::to_string(m.w) + "x" +
                std::to_string(m.h) + " image: " + cairo_status_to_string(cairo_status(m.cr)));
  cairo_t* cr = m.cr;
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);

  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  // Area outside the planning bounds is tinted so the bounds read at a glance.
  m.setColour(palette::kOutOfBounds);
  cairo_rectangle(cr, m.x0, m.y0, m.plotW(), m.plotH());
  cairo_fill(cr);
  const Bounds& b = scene.bounds.empty() ? m.view : scene.bounds;
  {
    const auto tl = m.px(b.xmin, b.ymax), br = m.px(b.xmax, b.ymin);
    m.setColour(palette::kFree);
    cairo_rectangle(cr, tl.x(), tl.y(), br.x() - tl.x(), br.y() - tl.y());
    cairo_fill(cr);
  }
  if (scene.grid) m.drawGrid(*scene.grid);

  m.beginPlot();
  for (const auto& o : scene.obstacles) {
    if (o.size() < 3) continue;
    m.polygonPath(o);
    m.setColour(palette::kObstacle);
    cairo_fill_preserve(cr);
    m.setColour(palette::kOccupied);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
  m.endPlot();

  // Plot frame, then the planning bounds on top.
  cairo_set_line_width(cr, 1.0);
  m.setColour(Colour::hex(0x808080));
  cairo_rectangle(cr, m.x0, m.y0, m.plotW(), m.plotH());
  cairo_stroke(cr);
  if (!scene.bounds.empty()) {
    const auto tl = m.px(b.xmin, b.ymax), br = m.px(b.xmax, b.ymin);
    m.setColour(palette::kFrame);
    cairo_set_line_width(cr, 1.5 * m.scale);
    cairo_rectangle(cr, tl.x(), tl.y(), br.x() - tl.x(), br.y() - tl.y());
    cairo_stroke(cr);
  }

  if (options.drawAxes) m.drawAxes();
  if (options.drawScaleBar) m.drawScaleBar();
  if (options.drawTitle) {
    const std::string title = options.title.empty() ? scene.name : options.title;
    if (!title.empty()) {
      m.font(16.0 * m.scale, true);
      m.setColour(palette::kFrame);
      cairo_move_to(cr, m.x0, m.y0 - 12.0 * m.scale);
      cairo_show_text(cr, title.c_str());
    }
  }
}

SceneRenderer::~SceneRenderer() = default;

void releaseRenderCaches() { cairo_debug_reset_static_data(); }
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

int SceneRenderer::width() const { return impl_->w; }
int SceneRenderer::height() const { return impl_->h; }
const Bounds& SceneRenderer::view() const { return impl_->view; }
double SceneRenderer::pixelsPerMetre() const { return impl_->ppm; }

Eigen::Vector2d SceneRenderer::toPixel(const Eigen::Vector2d& world) const {
  return impl_->px(world);
}

Eigen::Vector2d SceneRenderer::toWorld(const Eigen::Vector2d& pixel) const {
  const Impl& m = *impl_;
  return {m.view.xmin + (pixel.x() - m.x0) / m.ppm, m.view.ymax - (pixel.y() - m.y0) / m.ppm};
}

void SceneRenderer::drawFootprint(const Polygon& robotFrame, const Pose2& pose,
                                  const Colour& colour, double fillAlpha) {
  Impl& m = *impl_;
  if (!pose.isFinite()) return;
  m.beginPlot();
  if (robotFrame.size() < 3) {
    const auto p = m.px(pose.x, pose.y);
    cairo_arc(m.cr, p.x(), p.y(), 4.0 * m.scale, 0.0, 2.0 * M_PI);
  } else {
    m.polygonPath(robotFrame.transformed(pose));
  }
  m.setColour(colour, fillAlpha * colour.a);
  cairo_fill_preserve(m.cr);
  m.setColour(colour);
  cairo_set_line_width(m.cr, 1.5 * m.scale);
  cairo_stroke(m.cr);
  m.endPlot();
}

void SceneRenderer::drawPath(const std::vector<Pose2>& path, const Colour& colour, double widthPx,
                             bool dashed) {
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(path.size());
  for (const auto& p : path) pts.push_back(p.position());
  drawPath(pts, colour, widthPx, dashed);
}

void SceneRenderer::drawPath(const std::vector<Eigen::Vector2d>& points, const Colour& colour,
                             double widthPx, bool dashed) {
  Impl& m = *impl_;
  if (points.size() < 2) return;
  m.beginPlot();
  m.polylinePath(points);
  m.setColour(colour);
  cairo_set_line_width(m.cr, widthPx);
  if (dashed) {
    const double dash[] = {4.0 * widthPx, 3.0 * widthPx};
    cairo_set_dash(m.cr, dash, 2, 0.0);
    cairo_set_line_cap(m.cr, CAIRO_LINE_CAP_BUTT);
  }
  cairo_stroke(m.cr);
  m.endPlot();
}

void SceneRenderer::drawCells(const std::vector<Eigen::Vector2d>& centres, double size,
                              const Colour& colour, double alpha) {
  Impl& m = *impl_;
  const double s = size * m.ppm;
  m.beginPlot();
  // The squares are painted opaque into an alpha-only group, which is then used as a mask:
  // overlaps are filled once (uniform alpha). Filling in chunks keeps cairo's box
  // tessellation near-linear (one path of 100k overlapping squares was ~28x slower).
  cairo_push_group_with_content(m.cr, CAIRO_CONTENT_ALPHA);
  cairo_set_source_rgba(m.cr, 0.0, 0.0, 0.0, 1.0);
  constexpr std::size_t kChunk = 16;
  std::size_t inPath = 0;
  for (const auto& c : centres) {
    if (!c.allFinite()) continue;
    const auto p = m.px(c);
    cairo_rectangle(m.cr, p.x() - 0.5 * s, p.y() - 0.5 * s, s, s);
    if (++inPath == kChunk) {
      cairo_fill(m.cr);
      inPath = 0;
    }
  }
  if (inPath) cairo_fill(m.cr);
  cairo_pattern_t* mask = cairo_pop_group(m.cr);
  m.setColour(colour, alpha * colour.a);
  cairo_mask(m.cr, mask);
  cairo_pattern_destroy(mask);
  m.endPlot();
}

void SceneRenderer::drawSweptOutline(const Polygon& robotFrame, const std::vector<Pose2>& poses,
                                     const Colour& colour, int every, double alpha) {
  Impl& m = *impl_;
  if (poses.empty()) return;
  if (robotFrame.size() < 3) {
    drawPath(poses, colour.withAlpha(std::min(1.0, 2.5 * alpha) * colour.a), 2.0 * m.scale);
    return;
  }
  every = std::max(1, every);
  std::vector<Polygon> shapes;
  for (std::size_t i = 0; i < poses.size(); ++i)
    if ((i % static_cast<std::size_t>(every) == 0 || i + 1 == poses.size()) && poses[i].isFinite())
      shapes.push_back(robotFrame.transformed(poses[i]));
  m.beginPlot();
  // All copies share the footprint's orientation, so a non-zero fill is their union.
  for (const auto& s : shapes) m.polygonPath(s);
  m.setColour(colour, alpha * colour.a);
  cairo_fill(m.cr);
  for (const auto& s : shapes) m.polygonPath(s);
  m.setColour(colour, std::min(1.0, 2.5 * alpha) * colour.a);
  cairo_set_line_width(m.cr, 0.75 * m.scale);
  cairo_stroke(m.cr);
  m.endPlot();
}

void SceneRenderer::drawArrow(const Pose2& pose, const Colour& colour, double lengthM,
                              double widthPx) {
  Impl& m = *impl_;
  if (!pose.isFinite()) return;
  if (lengthM <= 0.0) lengthM = 0.04 * std::max(m.view.width(), m.view.height());
  const auto a = m.px(pose.x, pose.y);
  const Eigen::Vector2d dir(std::cos(pose.yaw), -std::sin(pose.yaw));  // pixel y is down
  const Eigen::Vector2d nrm(-dir.y(), dir.x());
  const double len = lengthM * m.ppm;
  const double head = std::min(len * 0.5, std::max(4.0 * widthPx, 9.0 * m.scale));
  const Eigen::Vector2d tip = a + len * dir, base = tip - head * dir;
  m.beginPlot();
  m.setColour(colour);
  cairo_set_line_width(m.cr, widthPx);
  cairo_move_to(m.cr, a.x(), a.y());
  cairo_line_to(m.cr, base.x(), base.y());
  cairo_stroke(m.cr);
  const Eigen::Vector2d l = base + 0.45 * head * nrm, r = base - 0.45 * head * nrm;
  cairo_move_to(m.cr, tip.x(), tip.y());
  cairo_line_to(m.cr, l.x(), l.y());
  cairo_line_to(m.cr, r.x(), r.y());
  cairo_close_path(m.cr);
  cairo_fill(m.cr);
  m.endPlot();
}

void SceneRenderer::drawText(const Eigen::Vector2d& world, const std::string& text,
                             const Colour& colour, double sizePx) {
  Impl& m = *impl_;
  if (!world.allFinite()) return;
  const auto p = m.px(world);
  m.font(sizePx);
  m.setColour(colour);
  cairo_move_to(m.cr, p.x(), p.y());
  cairo_show_text(m.cr, text.c_str());
}

void SceneRenderer::drawStartGoal() {
  Impl& m = *impl_;
  const double longest = std::max(m.view.width(), m.view.height());
  const double arrow = std::max(0.04 * longest, 1.3 * m.footprint.circumscribedRadius());
  auto one = [&](const std::optional<Pose2>& p, const Colour& c, const char* label) {
    if (!p) return;
    drawFootprint(m.footprint, *p, c, 0.35);
    drawArrow(*p, c, arrow, 2.0 * m.scale);
    const double off = std::max(m.footprint.circumscribedRadius(), 0.01 * longest);
    drawText(Eigen::Vector2d(p->x + off, p->y + off), label, c, 13.0 * m.scale);
  };
  one(m.start, palette::kStart, "start");
  one(m.goal, palette::kGoal, "goal");
}

void SceneRenderer::drawLegend(const std::vector<LegendEntry>& entries) {
  Impl& m = *impl_;
  if (entries.empty()) return;
  cairo_t* cr = m.cr;
  const double s = m.scale, row = 18.0 * s, swatch = 26.0 * s, pad = 8.0 * s;
  m.font(12.0 * s);
  double tw = 0.0;
  for (const auto& e : entries) tw = std::max(tw, m.textWidth(e.label));
  const double bw = pad * 3.0 + swatch + tw, bh = pad * 2.0 + row * entries.size();
  const double bx = m.x0 + m.plotW() - bw - 8.0 * s, by = m.y0 + 8.0 * s;
  cairo_save(cr);
  cairo_rectangle(cr, bx, by, bw, bh);
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.88);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.5, 0.5, 0.5);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const double cy = by + pad + row * (i + 0.5), sx = bx + pad;
    cairo_save(cr);
    switch (e.style) {
      case LegendEntry::Style::Dashed: {
        const double dash[] = {6.0 * s, 4.0 * s};
        cairo_set_dash(cr, dash, 2, 0.0);
      }
        [[fallthrough]];
      case LegendEntry::Style::Line:
        m.setColour(e.colour);
        cairo_set_line_width(cr, 2.5 * s);
        cairo_move_to(cr, sx, cy);
        cairo_line_to(cr, sx + swatch, cy);
        cairo_stroke(cr);
        break;
      case LegendEntry::Style::Fill:
        cairo_rectangle(cr, sx, cy - 0.35 * row, swatch, 0.7 * row);
        m.setColour(e.colour, 0.35 * e.colour.a);
        cairo_fill_preserve(cr);
        m.setColour(e.colour);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
        break;
      case LegendEntry::Style::Marker:
        cairo_arc(cr, sx + 0.5 * swatch, cy, 4.0 * s, 0.0, 2.0 * M_PI);
        m.setColour(e.colour);
        cairo_fill(cr);
        break;
    }
    cairo_restore(cr);
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
    cairo_move_to(cr, sx + swatch + pad, cy + 4.0 * s);
    cairo_show_text(cr, e.label.c_str());
  }
  cairo_restore(cr);
}

void SceneRenderer::writePng(const std::string& path) const {
  cairo_surface_flush(impl_->surface);
  const cairo_status_t st = cairo_surface_write_to_png(impl_->surface, path.c_str());
  if (st != CAIRO_STATUS_SUCCESS)
    throw Error(path + ": cannot write PNG: " + cairo_status_to_string(st));
}

}  // namespace wmrnav
