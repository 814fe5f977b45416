// wmrnav info SCENE: what a scene contains and whether its start and goal are usable.
#include <iostream>
#include <memory>

#include "Command.h"
#include "SceneOptions.h"
#include "wmrnav/collision/CollisionWorld.h"

namespace wmrnav::cli {
namespace {

void poseReport(std::ostream& out, const char* label, const std::optional<Pose2>& pose,
                const Scene& scene, const CollisionWorld& world) {
  if (!pose) {
    out << label << ": not set\n";
    return;
  }
  const bool inBounds = scene.bounds.contains(pose->x, pose->y);
  const bool collides = world.inCollision(*pose);
  out << label << ": " << formatPose(*pose) << " " << (inBounds && !collides ? "valid" : "invalid");
  if (!inBounds) out << " (out of bounds)";
  if (collides) out << " (in collision)";
  out << ", clearance " << num(world.clearance(*pose)) << " m\n";
}

int run(const SceneOptions& opts) {
  const Scene s = opts.load();
  const CollisionWorld world(s);
  auto& out = std::cout;
  out << "scene: " << s.name << " (" << s.sourcePath << ")\n";
  const Bounds& b = s.bounds;
  out << "bounds: x [" << num(b.xmin) << ", " << num(b.xmax) << "] y [" << num(b.ymin) << ", "
      << num(b.ymax) << "] m, " << num(b.width()) << " x " << num(b.height()) << " m\n";
  double area = 0.0;
  for (const auto& o : s.obstacles) area += o.area();
  out << "obstacles: " << s.obstacles.size() << " polygons, area " << num(area) << " m^2\n";
  if (s.grid) {
    const auto& g = *s.grid;
    out << "grid: " << g.width() << " x " << g.height() << " cells, resolution "
        << num(g.resolution()) << " m, origin (" << num(g.origin().x()) << ", "
        << num(g.origin().y()) << ")\n";
    out << "cells: free " << g.count(CellState::Free) << ", occupied "
        << g.count(CellState::Occupied) << ", unknown " << g.count(CellState::Unknown)
        << " (unknown " << (g.unknownIsOccupied() ? "blocked" : "free") << ")\n";
  } else {
    out << "grid: none\n";
  }
  out << "free fraction: " << num(s.freeFraction()) << "\n";
  const auto& r = s.robot;
  if (r.isPoint()) {
    out << "footprint: point robot\n";
  } else {
    const Bounds fb = r.footprint.bounds();
    out << "footprint: " << r.footprint.size() << " vertices, x [" << num(fb.xmin) << ", "
        << num(fb.xmax) << "] y [" << num(fb.ymin) << ", " << num(fb.ymax) << "] m, "
        << num(fb.width()) << " x " << num(fb.height()) << " m, area " << num(r.footprint.area())
        << " m^2\n";
  }
  out << "circumscribed radius: " << num(world.circumscribedRadius()) << " m\n";
  out << "inscribed radius: " << num(world.inscribedRadius()) << " m\n";
  out << "wheel radius r: " << num(r.wheelRadius) << " m\n";
  out << "half axle L: " << num(r.halfAxle) << " m\n";
  out << "max wheel speed: " << num(r.maxWheelSpeed) << " rad/s (v <= " << num(r.maxLinearSpeed())
      << " m/s, |w| <= " << num(r.maxAngularSpeed()) << " rad/s)\n";
  if (std::isfinite(r.maxWheelAccel))
    out << "max wheel accel: " << num(r.maxWheelAccel) << " rad/s^2\n";
  poseReport(out, "start", s.start, s, world);
  poseReport(out, "goal", s.goal, s, world);
  return 0;
}

}  // namespace

WMRNAV_COMMAND("info", "Describe a scene: bounds, obstacles or grid, robot, start/goal validity",
               [](CLI::App& sub) -> std::function<int()> {
                 auto opts = std::make_shared<SceneOptions>();
                 opts->add(sub);
                 return [opts] { return run(*opts); };
               });

}  // namespace wmrnav::cli
