// wmrnav check SCENE X Y YAW: is the robot's footprint at this pose valid? Exit 0 yes, 1 no.
#include <iostream>
#include <memory>

#include "Command.h"
#include "SceneOptions.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"

namespace wmrnav::cli {
namespace {

struct CheckArgs {
  SceneOptions scene;
  double x = 0.0, y = 0.0, yaw = 0.0;
};

int run(const CheckArgs& a) {
  const Scene s = a.scene.load();
  const CollisionWorld world(s);
  const Pose2 pose(a.x, a.y, wrapAngle(a.yaw));
  const bool inBounds = s.bounds.contains(pose.x, pose.y);
  const bool collides = world.inCollision(pose);
  const bool valid = inBounds && !collides;
  std::cout << "pose: " << formatPose(pose) << "\n"
            << "in bounds: " << (inBounds ? "yes" : "no") << "\n"
            << "collision: " << (collides ? "yes" : "no") << "\n"
            << "clearance: " << num(world.clearance(pose)) << " m\n"
            << (valid ? "valid" : "invalid") << "\n";
  return valid ? 0 : 1;
}

}  // namespace

WMRNAV_COMMAND(
    "check", "Check one pose: in bounds, footprint collision, clearance (exit 0 valid, 1 not)",
    [](CLI::App& sub) -> std::function<int()> {
      auto a = std::make_shared<CheckArgs>();
      a->scene.add(sub);
      sub.add_option("x", a->x, "Reference point x [m]")->required()->check(finiteNumber());
      sub.add_option("y", a->y, "Reference point y [m]")->required()->check(finiteNumber());
      sub.add_option("yaw", a->yaw, "Heading [rad], CCW from +x")
          ->required()
          ->check(finiteNumber());
      return [a] { return run(*a); };
    });

}  // namespace wmrnav::cli
