// Scene-loading options shared by every subcommand that takes a SCENE: the positional file and
// overrides of start, goal, robot geometry and image-map parameters.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav::cli {

/// "X,Y,YAW" → pose (yaw in rad, wrapped); nullopt unless three finite numbers.
std::optional<Pose2> parsePose(const std::string& text);
/// "LxW" (e.g. 0.5x0.4) → positive finite length and width; nullopt otherwise.
std::optional<std::pair<double, double>> parseRectangle(const std::string& text);

/// CLI11 validators whose messages name the expected form; CLI11 prefixes the option name.
CLI::Validator poseValidator();
CLI::Validator positiveNumber();
CLI::Validator finiteNumber();

struct SceneOptions {
  std::string scenePath;
  std::string start, goal, footprint;  // raw, validated at parse time
  std::optional<double> wheelRadius, halfAxle, maxWheelSpeed;
  std::optional<double> resolution, threshold;
  bool unknownFree = false;

  /// Adds the positional SCENE and the override options to a subcommand.
  void add(CLI::App& app);
  /// Loads the scene and applies the overrides. Throws the loaders' ParseError, or
  /// InvalidArgument naming the option / the scene file when the result is inconsistent.
  Scene load() const;
};

/// "(x, y, yaw)" with a fixed number of decimals, for messages and reports.
std::string formatPose(const Pose2& p);
/// Shortest round-trippable-enough decimal (up to 6 significant digits).
std::string num(double v);

}  // namespace wmrnav::cli
