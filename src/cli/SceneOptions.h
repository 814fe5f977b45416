// Scene-loading options shared by every subcommand that takes a SCENE: the positional file and
// overrides of start, goal, robot geometry and image-map parameters.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/scene/Pose2.h"
#include "wmrnav/scene/Scene.h"

namespace wmrnav::cli {

/// "X,Y,YAW" → pose (yaw in rad, wrapped); nullopt unless three finite numbers.
std::optional<Pose2> parsePose(const std::string& text);

/// CLI11 validators whose messages name the expected form; CLI11 prefixes the option name.
CLI::Validator poseValidator();
CLI::Validator positiveNumber();
CLI::Validator finiteNumber();
/// A finite number in [lo, hi] (NaN, inf, and out-of-range values named in the message).
CLI::Validator numberIn(double lo, double hi, const std::string& unit = "");
/// A whole number in [lo, hi] ("2.5", "1e3x", "99999999999" rejected).
CLI::Validator integerIn(long long lo, long long hi);

/// Start and goal as an input check every subcommand shares (whatever the planner): throws
/// InvalidArgument "start (x, y, yaw): the footprint overlaps obstacle 7" / "... is outside the
/// map bounds [..]" / "... overlaps occupied map cells near (x, y)". One line, exit 2.
void checkStartGoal(const Scene& scene, const CollisionWorld& world);
/// The reason a pose is invalid for the scene's robot, empty when it is valid.
std::string poseProblem(const Scene& scene, const CollisionWorld& world, const Pose2& pose);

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
  /// Files this scene comes from (scene, footprint file): outputs must not replace them.
  std::vector<std::string> inputFiles() const;
};

/// "(x, y, yaw)" with a fixed number of decimals, for messages and reports.
std::string formatPose(const Pose2& p);
/// Shortest round-trippable-enough decimal (up to 6 significant digits).
std::string num(double v);

}  // namespace wmrnav::cli
