#include "wmrnav/scene/RosMapLoader.h"

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/Yaml.h"
#include "wmrnav/scene/RasterImage.h"

namespace wmrnav {
namespace {

/// The YAML side of a ROS map, as read (image already resolved against the YAML's folder).
struct RosMapInfo {
  std::string image;        ///< absolute or YAML-relative path resolved to a usable path
  double resolution = 0.0;  ///< metres per pixel
  Eigen::Vector3d origin{0.0, 0.0, 0.0};  ///< x, y, yaw of the lower-left pixel
  bool negate = false;
  double occupiedThresh = 0.65;
  double freeThresh = 0.196;
  enum class Mode { Trinary, Scale, Raw } mode = Mode::Trinary;
};

RosMapInfo readInfo(const YamlFile& f) {
  const YAML::Node& root = f.root();
  if (!root.IsMap())
    throw ParseError(f.path(), "",
                     "expected a ROS map YAML (a mapping with image: and resolution:)");
  f.requireMap(
      root, "ROS map",
      {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"});
  RosMapInfo info;
  const YAML::Node img = f.required(root, "image", "image");
  info.image = f.resolve(f.string(img, "image"));
  const YAML::Node res = f.required(root, "resolution", "resolution");
  info.resolution = f.number(res, "resolution");
  if (!(info.resolution > 0.0)) f.fail(res, "resolution must be positive");
  const YAML::Node origin = f.required(root, "origin", "origin");
  const auto o = f.numbers(origin, "origin", 3, 3);
  info.origin = {o[0], o[1], o[2]};
  if (std::abs(o[2]) > 1e-9)
    f.fail(origin, "origin yaw " + std::to_string(o[2]) +
                       " is not supported (Nav2 costmaps ignore it; rotate the image instead)");
  if (root["negate"]) info.negate = f.boolean(root["negate"], "negate");
  if (root["occupied_thresh"])
    info.occupiedThresh = f.number(root["occupied_thresh"], "occupied_thresh");
  if (root["free_thresh"]) info.freeThresh = f.number(root["free_thresh"], "free_thresh");
  if (!(info.freeThresh >= 0.0 && info.freeThresh <= info.occupiedThresh &&
        info.occupiedThresh <= 1.0))
    f.fail(root["occupied_thresh"] ? root["occupied_thresh"] : root,
           "thresholds must satisfy 0 <= free_thresh <= occupied_thresh <= 1");
  if (const YAML::Node m = root["mode"]) {
    const std::string s = f.string(m, "mode");
    if (s == "trinary")
      info.mode = RosMapInfo::Mode::Trinary;
    else if (s == "scale")
      info.mode = RosMapInfo::Mode::Scale;
    else if (s == "raw")
      info.mode = RosMapInfo::Mode::Raw;
    else
      f.fail(m, "mode '" + s + "' unknown (expected trinary, scale or raw)");
  }
  return info;
}

}  // namespace

OccupancyGrid loadRosMap(const std::string& yamlPath, bool unknownIsOccupied) {
  const YamlFile f(yamlPath);
  const RosMapInfo info = readInfo(f);
  std::error_code ec;  // non-throwing: a name too long for the OS is "not found"
  if (!std::filesystem::exists(info.image, ec))
    f.fail(f.root()["image"], "image file '" + info.image + "' not found");
  const RasterImage img = readImage(info.image);

  OccupancyGrid grid(img.width, img.height, info.resolution, {info.origin.x(), info.origin.y()},
                     CellState::Unknown);
  grid.setUnknownIsOccupied(unknownIsOccupied);
  const double maxv = img.maxValue;
  // Like map_server: colour = mean of the colour channels; in trinary mode an alpha channel is
  // averaged in too (map_server's historical behaviour), otherwise alpha only marks transparency.
  const bool hasAlpha = img.channels == 2 || img.channels == 4;
  const int colourChannels = img.channels >= 3 ? 3 : 1;
  const int avgChannels =
      colourChannels + (hasAlpha && info.mode == RosMapInfo::Mode::Trinary ? 1 : 0);
  const int alphaIndex = img.channels - 1;
  for (int row = 0; row < img.height; ++row) {
    const int cy = img.height - 1 - row;  // image row 0 is the top of the map
    for (int cx = 0; cx < img.width; ++cx) {
      double sum = 0.0;
      for (int k = 0; k < avgChannels; ++k)
        sum += img.at(cx, row, k == colourChannels ? alphaIndex : k);
      const double v = sum / avgChannels;
      CellState s = CellState::Unknown;
      if (info.mode == RosMapInfo::Mode::Raw) {
        // Raw: the (negated) value is an occupancy percentage; >100 (e.g. 255 = -1) is unknown.
        const double pct = (info.negate ? maxv - v : v) * (255.0 / maxv);
        if (pct <= 100.0) {
          const double p = pct / 100.0;
          s = p > info.occupiedThresh ? CellState::Occupied
              : p < info.freeThresh   ? CellState::Free
                                      : CellState::Unknown;
        }
      } else {
        const double p = info.negate ? v / maxv : (maxv - v) / maxv;
        if (p > info.occupiedThresh) {
          s = CellState::Occupied;
        } else if (p < info.freeThresh) {
          s = CellState::Free;
        } else if (info.mode == RosMapInfo::Mode::Scale) {
          // map_server writes a cost 1..99 here (non-lethal in Nav2); we have no costs, so
          // opaque in-between pixels are free and transparent ones unknown.
          const bool transparent = hasAlpha && img.at(cx, row, alphaIndex) < maxv;
          s = transparent ? CellState::Unknown : CellState::Free;
        }
      }
      grid.set(cx, cy, s);
    }
  }
  return grid;
}

}  // namespace wmrnav
