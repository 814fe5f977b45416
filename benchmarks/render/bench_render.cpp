// Cost of drawing scenes with SceneRenderer, against a per-cell-rectangle grid baseline drawn
// in the same process at the same image size.
#include <benchmark/benchmark.h>
#include <cairo.h>

#include <filesystem>
#include <map>
#include <random>

#include "BenchData.h"
#include "wmrnav/render/SceneRenderer.h"
#include "wmrnav/scene/SceneLoader.h"

namespace {

using namespace wmrnav;

const Scene* loadOrSkip(benchmark::State& state, const char* rel) {
  static std::map<std::string, Scene> cache;
  const auto path = bench::dataDir() / rel;
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("shared data not found: " + path.string()).c_str());
    return nullptr;
  }
  auto it = cache.find(rel);
  if (it == cache.end()) it = cache.emplace(rel, loadScene(path.string())).first;
  return &it->second;
}

// Background layers at 1200 px (grid image or polygons, frame, axes, scale bar, title).
void BM_SceneBackground(benchmark::State& state, const char* rel) {
  const Scene* s = loadOrSkip(state, rel);
  if (!s) return;
  for (auto _ : state) {
    SceneRenderer r(*s);
    benchmark::DoNotOptimize(r.width());
  }
}
BENCHMARK_CAPTURE(BM_SceneBackground, ros_warehouse, "ros/warehouse.yaml")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneBackground, movingai_boston_1024, "movingai_street/Boston_1_1024.map")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SceneBackground, warehouse_svg, "polygon/warehouse.svg")
    ->Unit(benchmark::kMillisecond);

// Baseline: the same grid drawn as one cairo rectangle per non-free cell (one path, one fill
// per state), on a white 1200 px surface with the renderer's transform.
void BM_GridPerCellRects(benchmark::State& state, const char* rel) {
  const Scene* s = loadOrSkip(state, rel);
  if (!s) return;
  const SceneRenderer layout(*s);  // only for the size and transform
  const OccupancyGrid& g = *s->grid;
  const double cell = g.resolution() * layout.pixelsPerMetre();
  for (auto _ : state) {
    cairo_surface_t* surf =
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, layout.width(), layout.height());
    cairo_t* cr = cairo_create(surf);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    for (CellState st : {CellState::Occupied, CellState::Unknown}) {
      for (int cy = 0; cy < g.height(); ++cy)
        for (int cx = 0; cx < g.width(); ++cx)
          if (g.at(cx, cy) == st) {
            const auto c = layout.toPixel(g.cellCenter(cx, cy));
            cairo_rectangle(cr, c.x() - 0.5 * cell, c.y() - 0.5 * cell, cell, cell);
          }
      const Colour col = st == CellState::Occupied ? palette::kOccupied : palette::kUnknown;
      cairo_set_source_rgb(cr, col.r, col.g, col.b);
      cairo_fill(cr);
    }
    cairo_surface_flush(surf);
    benchmark::DoNotOptimize(cairo_image_surface_get_data(surf));
    cairo_destroy(cr);
    cairo_surface_destroy(surf);
  }
}
BENCHMARK_CAPTURE(BM_GridPerCellRects, ros_warehouse, "ros/warehouse.yaml")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GridPerCellRects, movingai_boston_1024, "movingai_street/Boston_1_1024.map")
    ->Unit(benchmark::kMillisecond);

// N expanded cells (A*-style overlay) on the warehouse SVG scene.
void BM_DrawCells(benchmark::State& state) {
  const Scene* s = loadOrSkip(state, "polygon/warehouse.svg");
  if (!s) return;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(s->bounds.xmin, s->bounds.xmax),
      uy(s->bounds.ymin, s->bounds.ymax);
  std::vector<Eigen::Vector2d> cells(static_cast<std::size_t>(state.range(0)));
  for (auto& c : cells) c = {ux(rng), uy(rng)};
  SceneRenderer r(*s);
  for (auto _ : state) r.drawCells(cells, 0.5, palette::kExpanded, 0.25);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_DrawCells)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// Baseline: the same squares as one cairo path filled once (non-zero rule gives the union),
// on a surface of the renderer's size.
void BM_DrawCellsSinglePath(benchmark::State& state) {
  const Scene* s = loadOrSkip(state, "polygon/warehouse.svg");
  if (!s) return;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(s->bounds.xmin, s->bounds.xmax),
      uy(s->bounds.ymin, s->bounds.ymax);
  std::vector<Eigen::Vector2d> cells(static_cast<std::size_t>(state.range(0)));
  for (auto& c : cells) c = {ux(rng), uy(rng)};
  const SceneRenderer layout(*s);
  const double side = 0.5 * layout.pixelsPerMetre();
  cairo_surface_t* surf =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, layout.width(), layout.height());
  cairo_t* cr = cairo_create(surf);
  for (auto _ : state) {
    for (const auto& c : cells) {
      const auto p = layout.toPixel(c);
      cairo_rectangle(cr, p.x() - 0.5 * side, p.y() - 0.5 * side, side, side);
    }
    cairo_set_source_rgba(cr, palette::kExpanded.r, palette::kExpanded.g, palette::kExpanded.b,
                          0.25);
    cairo_fill(cr);
  }
  cairo_destroy(cr);
  cairo_surface_destroy(surf);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_DrawCellsSinglePath)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

// Encoding a 1200 px picture to PNG.
void BM_WritePng(benchmark::State& state) {
  const Scene* s = loadOrSkip(state, "ros/warehouse.yaml");
  if (!s) return;
  SceneRenderer r(*s);
  const auto path = (std::filesystem::temp_directory_path() / "wmrnav_bench_render.png").string();
  for (auto _ : state) r.writePng(path);
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePng)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
