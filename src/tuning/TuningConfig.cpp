#include "wmrnav/tuning/TuningConfig.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "YamlRead.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/tuning/GaConfig.h"

namespace wmrnav {
using namespace tuning_detail;
namespace fs = std::filesystem;

const std::vector<std::string>& tunableGainNames() {
  static const std::vector<std::string> names = {"K_d", "K_theta", "K_vartheta", "K_v",
                                                 "K_omega"};
  return names;
}

Gains applyGenes(const Gains& base, const std::vector<GeneSpec>& genes,
                 const std::vector<double>& values) {
  if (genes.size() != values.size()) throw InvalidArgument("applyGenes: size mismatch");
  Gains g = base;
  for (std::size_t i = 0; i < genes.size(); ++i) {
    const std::string& n = genes[i].name;
    double* dst = n == "K_d"          ? &g.Kd
                  : n == "K_theta"    ? &g.Ktheta
                  : n == "K_vartheta" ? &g.Kvartheta
                  : n == "K_v"        ? &g.Kv
                  : n == "K_omega"    ? &g.Komega
                                      : nullptr;
    if (!dst) throw InvalidArgument("applyGenes: unknown gain '" + n + "'");
    *dst = values[i];
  }
  return g;
}

namespace {
std::string resolve(const std::string& source, const std::string& rel) {
  const fs::path p(rel);
  if (p.is_absolute()) return rel;
  return (fs::path(source).parent_path() / p).lexically_normal().string();
}

std::vector<TrackingCaseSpec> parseCases(const std::string& file, const YAML::Node& list,
                                         const std::string& what) {
  if (!list.IsSequence()) fail(file, list, what + ": expected a list of cases");
  std::vector<TrackingCaseSpec> out;
  for (const auto& c : list) {
    requireMap(file, c, what + "[]", {"name", "scene", "waypoints", "order"});
    for (const char* k : {"name", "scene", "waypoints"})
      if (!c[k]) fail(file, c, what + "[]: missing '" + k + "'");
    TrackingCaseSpec s;
    s.name = string(file, c["name"], what + "[].name");
    s.position = file + ":" + where(c);
    s.scene = resolve(file, string(file, c["scene"], what + "[" + s.name + "].scene"));
    const YAML::Node& w = c["waypoints"];
    if (!w.IsSequence()) fail(file, w, what + "[" + s.name + "].waypoints: expected [[x, y], ...]");
    for (const auto& p : w) {
      if (!p.IsSequence() || p.size() != 2)
        fail(file, p, what + "[" + s.name + "].waypoints: expected [x, y]");
      s.waypoints.emplace_back(number(file, p[0], "waypoint x"), number(file, p[1], "waypoint y"));
    }
    if (c["order"])
      s.order = static_cast<int>(integer(file, c["order"], what + "[" + s.name + "].order", 2, 8));
    if (s.waypoints.size() < static_cast<std::size_t>(s.order))
      fail(file, w, what + "[" + s.name + "]: need at least 'order' (" + std::to_string(s.order) +
                        ") waypoints");
    for (const auto& o : out)
      if (o.name == s.name) fail(file, c["name"], what + ": duplicate case '" + s.name + "'");
    out.push_back(std::move(s));
  }
  return out;
}
}  // namespace

std::string TuningConfig::defaultPath() {
  return FuzzyController::configPath("tuning/default.yaml");
}

TuningConfig TuningConfig::fromYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "", "cannot open tuning config");
  std::stringstream ss;
  ss << in.rdbuf();
  return fromYamlString(ss.str(), path);
}

TuningConfig TuningConfig::fromYamlString(const std::string& yaml, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ParseError(file,
                     e.mark.is_null() ? std::string()
                                      : std::to_string(e.mark.line + 1) + ":" +
                                            std::to_string(e.mark.column + 1),
                     e.msg);
  }
  requireMap(file, root, "tuning config",
             {"fuzzy", "base_gains", "lookahead", "genes", "ga", "simulation", "cost", "training",
              "held_out"});
  TuningConfig c;
  c.source = file;
  if (root["fuzzy"]) c.fuzzyFile = resolve(file, string(file, root["fuzzy"], "fuzzy"));
  if (root["base_gains"])
    c.baseGainsFile = resolve(file, string(file, root["base_gains"], "base_gains"));
  if (root["lookahead"]) {
    c.lookahead = number(file, root["lookahead"], "lookahead");
    if (!(c.lookahead > 0)) fail(file, root["lookahead"], "lookahead must be > 0");
  }
  if (!root["genes"]) fail(file, root, "missing 'genes'");
  c.genes = GaConfig::parseGenes(root["genes"], file);
  for (std::size_t i = 0; i < c.genes.size(); ++i) {
    const auto& names = tunableGainNames();
    if (std::find(names.begin(), names.end(), c.genes[i].name) == names.end())
      fail(file, root["genes"][i],
           "genes: '" + c.genes[i].name + "' is not a gain (K_d, K_theta, K_vartheta, K_v, K_omega)");
    if (!(c.genes[i].lower > 0))
      fail(file, root["genes"][i], "genes[" + c.genes[i].name + "]: gains must stay > 0 (min > 0)");
  }
  if (root["ga"]) c.ga = GaConfig::parseParams(root["ga"], file);
  if (const YAML::Node s = root["simulation"]) {
    requireMap(file, s, "simulation",
               {"rate", "reference_speed", "timeout_factor", "timeout_slack", "goal_tolerance",
                "yaw_tolerance"});
    auto pos = [&](const char* key, double& dst, double lo) {
      if (!s[key]) return;
      dst = number(file, s[key], std::string("simulation.") + key);
      if (!(dst > lo)) fail(file, s[key], std::string("simulation.") + key + ": out of range");
    };
    pos("rate", c.sim.rate, 0.0);
    pos("reference_speed", c.sim.referenceSpeed, 0.0);
    pos("timeout_factor", c.sim.timeoutFactor, 0.999999);
    pos("timeout_slack", c.sim.timeoutSlack, -1e-12);
    pos("goal_tolerance", c.sim.goalPositionTolerance, 0.0);
    pos("yaw_tolerance", c.sim.goalYawTolerance, 0.0);
  }
  if (const YAML::Node w = root["cost"]) {
    requireMap(file, w, "cost",
               {"wheel_speed", "cross_track", "max_cross_track", "time", "collision", "timeout", "not_reached",
                "remaining"});
    const std::pair<const char*, double*> keys[] = {
        {"wheel_speed", &c.cost.wheelSpeed}, {"cross_track", &c.cost.crossTrack},
        {"max_cross_track", &c.cost.maxCrossTrack},
        {"time", &c.cost.time},              {"collision", &c.cost.collision},
        {"timeout", &c.cost.timeout},        {"not_reached", &c.cost.notReached},
        {"remaining", &c.cost.remaining}};
    for (const auto& [key, dst] : keys) {
      if (!w[key]) continue;
      *dst = number(file, w[key], std::string("cost.") + key);
      if (*dst < 0) fail(file, w[key], std::string("cost.") + key + ": must be >= 0");
    }
  }
  if (!root["training"]) fail(file, root, "missing 'training'");
  c.training = parseCases(file, root["training"], "training");
  if (c.training.empty()) fail(file, root["training"], "training: no cases");
  if (root["held_out"]) c.heldOut = parseCases(file, root["held_out"], "held_out");
  return c;
}

std::vector<TrackingCase> loadTrackingCases(const std::vector<TrackingCaseSpec>& specs) {
  std::map<std::string, std::shared_ptr<const Scene>> scenes;
  std::vector<TrackingCase> out;
  for (const auto& s : specs) {
    auto& scene = scenes[s.scene];
    if (!scene) scene = std::make_shared<const Scene>(loadScene(s.scene));
    ReferencePath path = [&] {
      try {
        return bsplineReferencePath(s.waypoints, s.order);
      } catch (const InvalidArgument& e) {
        throw ParseError(s.position, "", "case '" + s.name + "': " + e.what());
      }
    }();
    try {
      out.push_back(makeTrackingCase(s.name, scene, std::move(path)));
    } catch (const GeometryError& e) {
      throw GeometryError(s.position + ": " + e.what());
    }
  }
  return out;
}

}  // namespace wmrnav
