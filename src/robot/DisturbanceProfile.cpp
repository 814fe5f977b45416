#include "wmrnav/robot/DisturbanceProfile.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "wmrnav/core/Error.h"
#include "wmrnav/core/Yaml.h"

namespace wmrnav {

bool DisturbanceProfile::isIdeal() const {
  return std::isinf(maxWheelAccel) && motorTimeConstant == 0.0 && wheelSpeedLimitFactor == 1.0 &&
         posePositionNoise == 0.0 && poseYawNoise == 0.0 && wheelSpeedNoise == 0.0 &&
         slipMean == 0.0 && slipStd == 0.0;
}

std::string DisturbanceProfile::invalidReason() const {
  if (!(maxWheelAccel > 0.0)) return "max_wheel_accel must be > 0";
  for (const auto& [k, v] :
       {std::pair<const char*, double>{"motor_time_constant", motorTimeConstant},
        {"pose_noise_position", posePositionNoise},
        {"pose_noise_yaw", poseYawNoise},
        {"wheel_speed_noise", wheelSpeedNoise},
        {"slip_std", slipStd}})
    if (!(v >= 0.0) || !std::isfinite(v)) return std::string(k) + " must be finite and >= 0";
  if (!(wheelSpeedLimitFactor > 0.0 && wheelSpeedLimitFactor <= 1.0))
    return "wheel_speed_limit_factor must be in (0, 1]";
  if (!(slipMean >= 0.0 && slipMean < 0.5)) return "slip_mean must be in [0, 0.5)";
  return {};
}

DisturbanceProfile DisturbanceProfile::named(const std::string& n,
                                             const std::string& realisticFile) {
  if (n == "ideal") return ideal();
  if (n == "realistic") {
    DisturbanceProfile p = fromYamlFile(realisticFile);
    p.name = "realistic";
    return p;
  }
  return fromYamlFile(n);
}

DisturbanceProfile DisturbanceProfile::fromYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw ParseError(path, "", "cannot open disturbance profile (ideal, realistic or a file)");
  std::stringstream ss;
  ss << in.rdbuf();
  DisturbanceProfile p = fromYamlString(ss.str(), path);
  p.name = std::filesystem::path(path).stem().string();
  return p;
}

DisturbanceProfile DisturbanceProfile::fromYamlString(const std::string& yaml,
                                                      const std::string& source) {
  DisturbanceProfile p;
  p.name = source;
  double seed = 1.0;
  const std::map<std::string, double*> fields = {
      {"seed", &seed},
      {"max_wheel_accel", &p.maxWheelAccel},
      {"motor_time_constant", &p.motorTimeConstant},
      {"wheel_speed_limit_factor", &p.wheelSpeedLimitFactor},
      {"pose_noise_position", &p.posePositionNoise},
      {"pose_noise_yaw", &p.poseYawNoise},
      {"wheel_speed_noise", &p.wheelSpeedNoise},
      {"slip_mean", &p.slipMean},
      {"slip_std", &p.slipStd}};
  readNumberMap(
      parseYaml(yaml, source), source, "disturbance profile", fields,
      [](const std::string&, double v) { return std::isnan(v) ? "is not a number" : ""; });
  if (!(seed >= 0.0) || seed != std::floor(seed) || seed > 9.0e15)
    throw ParseError(source, 0, "seed must be a non-negative integer");
  p.seed = static_cast<std::uint64_t>(seed);
  if (std::string r = p.invalidReason(); !r.empty()) throw ParseError(source, 0, r);
  return p;
}

}  // namespace wmrnav
