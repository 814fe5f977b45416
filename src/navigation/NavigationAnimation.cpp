#include "wmrnav/navigation/NavigationAnimation.h"

#include <cairo.h>
#include <gif_lib.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

struct View {
  double scale = 1.0, x0 = 0.0, y1 = 0.0;
  int w = 0, h = 0;
  double px(double x) const { return (x - x0) * scale; }
  double py(double y) const { return (y1 - y) * scale; }
};

View makeView(const Scene& s, int widthPx) {
  View v;
  const Bounds& b = s.bounds;
  v.scale = widthPx / std::max(b.width(), 1e-6);
  v.x0 = b.xmin;
  v.y1 = b.ymax;
  v.w = widthPx;
  v.h = std::max(1, static_cast<int>(std::ceil(b.height() * v.scale)));
  return v;
}

void polygonPath(cairo_t* cr, const View& v, const Polygon& p) {
  cairo_new_path(cr);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, v.px(p[i].x()), v.py(p[i].y()));
    else
      cairo_line_to(cr, v.px(p[i].x()), v.py(p[i].y()));
  }
  cairo_close_path(cr);
}

void drawFrame(cairo_t* cr, const View& v, const DynamicScenario& sc, const NavResult& r,
               std::size_t k) {
  const NavFrame& f = r.frames[k];
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  if (sc.scene.grid) {
    const OccupancyGrid& g = *sc.scene.grid;
    cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x)
        if (g.blocked(x, y)) {
          const Eigen::Vector2d c = g.cellCenter(x, y);
          const double hr = 0.5 * g.resolution();
          cairo_rectangle(cr, v.px(c.x() - hr), v.py(c.y() + hr), 2 * hr * v.scale,
                          2 * hr * v.scale);
        }
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0.4, 0.4, 0.4);
  for (const Polygon& p : sc.scene.obstacles) {
    polygonPath(cr, v, p);
    cairo_fill(cr);
  }
  for (std::size_t u = 0; u < sc.unknown.size(); ++u) {
    polygonPath(cr, v, sc.unknown[u]);
    const bool seen = u < f.revealed.size() && f.revealed[u];
    if (seen) {
      cairo_set_source_rgb(cr, 0.55, 0.1, 0.1);
      cairo_fill(cr);
    } else {
      const double dash[] = {4.0};
      cairo_set_dash(cr, dash, 1, 0);
      cairo_set_source_rgb(cr, 0.55, 0.1, 0.1);
      cairo_set_line_width(cr, 1.5);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
  }
  // Trail of the robot up to this frame.
  cairo_set_source_rgb(cr, 0.8, 0.5, 0.2);
  cairo_set_line_width(cr, 1.0);
  for (std::size_t j = 0; j <= k; ++j) {
    const Pose2& p = r.frames[j].robot;
    if (j == 0)
      cairo_move_to(cr, v.px(p.x), v.py(p.y));
    else
      cairo_line_to(cr, v.px(p.x), v.py(p.y));
  }
  cairo_stroke(cr);
  // Plan.
  if (f.plan.size() >= 2) {
    cairo_set_source_rgb(cr, 0.0, 0.6, 0.0);
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, v.px(f.plan[0].x()), v.py(f.plan[0].y()));
    for (const auto& q : f.plan) cairo_line_to(cr, v.px(q.x()), v.py(q.y()));
    cairo_stroke(cr);
  }
  // Moving obstacles, then the tracks and predictions.
  cairo_set_source_rgb(cr, 0.2, 0.4, 1.0);
  for (const Polygon& p : f.obstacles) {
    polygonPath(cr, v, p);
    cairo_fill(cr);
  }
  cairo_set_line_width(cr, 1.0);
  for (const auto& tr : f.tracks) {
    cairo_set_source_rgb(cr, 0.0, 0.0, 0.6);
    cairo_new_path(cr);
    cairo_arc(cr, v.px(tr.position.x()), v.py(tr.position.y()), tr.radius * v.scale, 0, 2 * kPi);
    cairo_stroke(cr);
    double shade = 0.3;
    for (const Prediction& p : tr.predictions) {
      cairo_set_source_rgb(cr, shade, shade, 1.0);
      cairo_new_path(cr);
      cairo_arc(cr, v.px(p.mean.x()), v.py(p.mean.y()), (tr.radius + 2.0 * p.sigma()) * v.scale, 0,
                2 * kPi);
      cairo_stroke(cr);
      shade += 0.2;
    }
  }
  // Robot.
  const Polygon fp = sc.scene.robot.isPoint() ? Polygon::rectangle(0.1, 0.1).transformed(f.robot)
                                              : sc.scene.robot.footprint.transformed(f.robot);
  cairo_set_source_rgb(cr, 1.0, 0.5, 0.0);
  polygonPath(cr, v, fp);
  cairo_fill(cr);
  // Goal.
  cairo_set_source_rgb(cr, 0.0, 0.6, 0.0);
  cairo_new_path(cr);
  cairo_arc(cr, v.px(sc.scene.goal->x), v.py(sc.scene.goal->y), 4, 0, 2 * kPi);
  cairo_fill(cr);
  // Time and speed scale.
  char text[96];
  std::snprintf(text, sizeof text, "t = %.1f s   speed scale %.2f", f.t, f.speedScale);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13);
  cairo_move_to(cr, 6, 16);
  cairo_show_text(cr, text);
}

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using CairoPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

}  // namespace

void writeNavigationPng(const DynamicScenario& sc, const NavResult& r, const std::string& path,
                        int widthPx) {
  if (r.frames.empty()) throw Error("writeNavigationPng: the run recorded no frames");
  const View v = makeView(sc.scene, widthPx);
  SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, v.w, v.h), cairo_surface_destroy);
  CairoPtr cr(cairo_create(s.get()), cairo_destroy);
  drawFrame(cr.get(), v, sc, r, r.frames.size() - 1);
  if (cairo_surface_write_to_png(s.get(), path.c_str()) != CAIRO_STATUS_SUCCESS)
    throw Error("cannot write '" + path + "'");
}

void writeNavigationGif(const DynamicScenario& sc, const NavResult& r, const std::string& path,
                        double delay, int widthPx) {
  if (r.frames.empty()) throw Error("writeNavigationGif: the run recorded no frames");
  const View v = makeView(sc.scene, widthPx);
  // Palette: 6x6x6 colour cube (216) + 40 greys.
  std::vector<GifColorType> colours(256);
  for (int i = 0; i < 216; ++i)
    colours[i] = {static_cast<GifByteType>(51 * (i / 36)),
                  static_cast<GifByteType>(51 * ((i / 6) % 6)),
                  static_cast<GifByteType>(51 * (i % 6))};
  for (int i = 216; i < 256; ++i) {
    const auto g = static_cast<GifByteType>((i - 216) * 255 / 39);
    colours[i] = {g, g, g};
  }
  int err = 0;
  GifFileType* gif = EGifOpenFileName(path.c_str(), false, &err);
  if (!gif) throw Error("cannot write '" + path + "': " + GifErrorString(err));
  auto fail = [&](const char* what) {
    EGifCloseFile(gif, &err);
    throw Error("writing '" + path + "' failed (" + what + ")");
  };
  ColorMapObject* map = GifMakeMapObject(256, colours.data());
  EGifSetGifVersion(gif, true);
  if (EGifPutScreenDesc(gif, v.w, v.h, 8, 0, map) == GIF_ERROR) {
    GifFreeMapObject(map);
    fail("screen");
  }
  GifFreeMapObject(map);
  // Loop forever (NETSCAPE2.0 application extension).
  unsigned char loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
      EGifPutExtensionBlock(gif, 3, loop) == GIF_ERROR || EGifPutExtensionTrailer(gif) == GIF_ERROR)
    fail("loop extension");
  SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, v.w, v.h), cairo_surface_destroy);
  CairoPtr cr(cairo_create(s.get()), cairo_destroy);
  std::vector<GifPixelType> line(static_cast<std::size_t>(v.w));
  const int centis = std::max(1, static_cast<int>(std::lround(delay * 100.0)));
  for (std::size_t k = 0; k < r.frames.size(); ++k) {
    drawFrame(cr.get(), v, sc, r, k);
    cairo_surface_flush(s.get());
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSAL_UNSPECIFIED;
    gcb.DelayTime = centis;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, ext) == GIF_ERROR) fail("frame delay");
    if (EGifPutImageDesc(gif, 0, 0, v.w, v.h, false, nullptr) == GIF_ERROR) fail("image");
    const unsigned char* data = cairo_image_surface_get_data(s.get());
    const int stride = cairo_image_surface_get_stride(s.get());
    for (int y = 0; y < v.h; ++y) {
      const auto* px = reinterpret_cast<const std::uint32_t*>(data + y * stride);
      for (int x = 0; x < v.w; ++x) {
        const int R = (px[x] >> 16) & 255, G = (px[x] >> 8) & 255, B = px[x] & 255;
        if (R == G && G == B)
          line[x] = static_cast<GifPixelType>(216 + (R * 39 + 127) / 255);
        else
          line[x] =
              static_cast<GifPixelType>(36 * ((R + 25) / 51) + 6 * ((G + 25) / 51) + (B + 25) / 51);
      }
      if (EGifPutLine(gif, line.data(), v.w) == GIF_ERROR) fail("pixels");
    }
  }
  if (EGifCloseFile(gif, &err) == GIF_ERROR)
    throw Error("closing '" + path + "' failed: " + GifErrorString(err));
}

}  // namespace wmrnav
