// ROS map_server YAML (the image it names: a fixed 4 x 4 PGM beside it, "map.pgm").
#include "FuzzCommon.h"
#include "wmrnav/scene/SceneLoader.h"
namespace {
void writeImage() {
  static bool done = false;
  if (done) return;
  std::ofstream((wmrnav::fuzz::workDir() / "map.pgm").string(), std::ios::binary)
      << "P5 4 4 255\n"
      << std::string(16, '\xff');
  done = true;
}
}  // namespace
WMRNAV_FUZZ_TARGET(writeImage();
                   (void)wmrnav::loadScene(wmrnav::fuzz::writeInput(data, size, "ros.yaml")))
