// What separates a simulated robot from a real one, as a named, seeded YAML profile
// (config/robots/*.yaml): the drive's dynamics (wheel acceleration limit, first-order motor lag,
// a lower wheel-speed limit) and the sensing and ground contact (Gaussian pose noise seen by the
// controller, Gaussian encoder/wheel-speed noise, per-wheel slip). "ideal" is all zeros: the
// paper's kinematic model. Keys (all optional, SI units):
//
//   seed: 1                      # random stream of every noise source
//   max_wheel_accel: 20.0        # [rad/s^2] min with the robot's own limit; .inf = none
//   motor_time_constant: 0.05    # [s] first-order lag of each wheel's speed loop; 0 = none
//   wheel_speed_limit_factor: 0.93  # wheel-speed saturation = factor * robot max_wheel_speed
//   pose_noise_position: 0.01    # [m] std-dev per axis of the pose the controller sees
//   pose_noise_yaw: 0.01         # [rad]
//   wheel_speed_noise: 0.1       # [rad/s] std-dev per wheel and step (encoder / speed loop)
//   slip_mean: 0.02              # fraction of wheel speed lost on the ground, both wheels
//   slip_std: 0.01               # per-wheel random part, drawn every step
//
// Units and where the `realistic` numbers come from: docs/control.md.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

namespace wmrnav {

struct DisturbanceProfile {
  std::string name = "ideal";
  std::uint64_t seed = 1;
  double maxWheelAccel = std::numeric_limits<double>::infinity();
  double motorTimeConstant = 0.0;
  double wheelSpeedLimitFactor = 1.0;
  double posePositionNoise = 0.0;
  double poseYawNoise = 0.0;
  double wheelSpeedNoise = 0.0;
  double slipMean = 0.0;
  double slipStd = 0.0;

  bool isIdeal() const;
  /// Empty when valid, else the reason (negative values, factor outside (0, 1], slip >= 1).
  std::string invalidReason() const;

  static DisturbanceProfile ideal() { return DisturbanceProfile(); }
  /// "ideal", "realistic" (the file `realisticFile`, i.e. config/robots/realistic.yaml) or a
  /// YAML file.
  static DisturbanceProfile named(const std::string& nameOrFile, const std::string& realisticFile);
  /// ParseError with file and line for unknown keys, non-numbers and invalid values.
  static DisturbanceProfile fromYamlFile(const std::string& path);
  static DisturbanceProfile fromYamlString(const std::string& yaml,
                                           const std::string& source = "<yaml>");
};

}  // namespace wmrnav
