// wmrnav render SCENE --png FILE: picture of the scene with the robot at start and goal.
#include <iostream>
#include <memory>

#include "Command.h"
#include "Report.h"
#include "SceneOptions.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/render/SceneRenderer.h"

namespace wmrnav::cli {
namespace {

struct RenderArgs {
  SceneOptions scene;
  std::string png;
  int size = 1200;
  std::string title;
};

int run(const RenderArgs& a) {
  checkOutputPath("--png", a.png, a.scene.inputFiles());
  const Scene s = a.scene.load();
  RenderOptions ro;
  ro.maxSide = a.size;
  ro.title = a.title;
  SceneRenderer r(s, ro);
  r.drawStartGoal();
  std::vector<LegendEntry> legend;
  if (s.start) legend.push_back({"start", palette::kStart, LegendEntry::Style::Fill});
  if (s.goal) legend.push_back({"goal", palette::kGoal, LegendEntry::Style::Fill});
  r.drawLegend(legend);
  writePngAtomically(r, a.png);
  std::cout << "wrote " << a.png << " (" << r.width() << " x " << r.height() << " px, "
            << num(r.pixelsPerMetre()) << " px/m)\n";
  return 0;
}

}  // namespace

WMRNAV_COMMAND(
    "render", "Draw a scene (obstacles or grid, robot at start and goal) into a PNG",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<RenderArgs>();
      a->scene.add(sub);
      sub.add_option("--png,-o", a->png, "Output PNG file")->required();
      sub.add_option("--size", a->size, "Longest image side [px]")->check(CLI::Range(64, 16384));
      sub.add_option("--title", a->title, "Title (default: the scene name)");
      return [a] { return run(*a); };
    });

}  // namespace wmrnav::cli
