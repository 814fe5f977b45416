#include "wmrnav/tuning/TuningConfig.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>

#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/Yaml.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/tuning/GaConfig.h"

namespace wmrnav {
namespace fs = std::filesystem;

const std::vector<std::string>& tunableParameterNames(const std::string& controller) {
  static const std::vector<std::string> fuzzy = {"K_d", "K_theta", "K_vartheta",
                                                 "K_v", "K_omega", "lookahead"};
  static const std::vector<std::string> pp = {"desired_speed", "lookahead_time", "min_lookahead",
                                              "max_lookahead"};
  static const std::vector<std::string> kan = {"k_x", "k_y", "k_theta", "max_reference_yaw_rate"};
  static const std::vector<std::string> none;
  if (controller == "fuzzy" || controller == "fuzzy_ff") return fuzzy;
  if (controller == "pure_pursuit") return pp;
  if (controller == "kanayama") return kan;
  return none;
}

void TuningConfig::selectController(const std::string& name) {
  auto it = controllerGenes.find(name);
  if (it == controllerGenes.end())
    throw InvalidArgument("tuning config " + source + ": no genes for controller '" + name + "'");
  controller = name;
  genes = it->second;
}

Gains applyGenes(const Gains& base, const std::vector<GeneSpec>& genes,
                 const std::vector<double>& values) {
  if (genes.size() != values.size()) throw InvalidArgument("applyGenes: size mismatch");
  Gains g = base;
  for (std::size_t i = 0; i < genes.size(); ++i) {
    const std::string& n = genes[i].name;
    double* dst = g.byName(n);
    if (!dst) throw InvalidArgument("applyGenes: unknown gain '" + n + "'");
    *dst = values[i];
  }
  return g;
}

namespace {
// "LxW" -> (length, width), both positive.
std::optional<std::pair<double, double>> rectangleOf(const std::string& t) {
  const auto x = t.find('x');
  if (x == std::string::npos) return std::nullopt;
  try {
    std::size_t a = 0, b = 0;
    const double l = std::stod(t.substr(0, x), &a), w = std::stod(t.substr(x + 1), &b);
    if (a != x || b != t.size() - x - 1 || !(l > 0) || !(w > 0)) return std::nullopt;
    return std::make_pair(l, w);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::vector<TrackingCaseSpec> parseCases(const YamlFile& f, const YAML::Node& list,
                                         const std::string& what) {
  if (!list.IsSequence()) f.fail(list, what + ": expected a list of cases");
  std::vector<TrackingCaseSpec> out;
  for (const auto& c : list) {
    f.requireMap(c, what + "[]", {"name", "scene", "waypoints", "order", "poses", "footprint"});
    for (const char* k : {"name", "scene"})
      if (!c[k]) f.fail(c, what + "[]: missing '" + k + "'");
    if (!c["waypoints"] == !c["poses"])
      f.fail(c, what + "[]: give exactly one of 'waypoints' and 'poses'");
    TrackingCaseSpec s;
    s.name = f.string(c["name"], what + "[].name");
    s.position = f.path() + ":" + YamlFile::position(c);
    s.scene = f.resolve(f.string(c["scene"], what + "[" + s.name + "].scene"));
    if (c["footprint"]) {
      s.footprint = f.string(c["footprint"], what + "[" + s.name + "].footprint");
      if (!rectangleOf(s.footprint)) s.footprint = f.resolve(s.footprint);
    }
    if (const YAML::Node& ps = c["poses"]) {
      if (!ps.IsSequence() || ps.size() < 2)
        f.fail(ps, what + "[" + s.name + "].poses: expected [[x, y, yaw], ...] (>= 2)");
      for (const auto& p : ps) {
        if (!p.IsSequence() || p.size() != 3)
          f.fail(p, what + "[" + s.name + "].poses: expected [x, y, yaw]");
        s.poses.push_back(
            Pose2{f.number(p[0], "pose x"), f.number(p[1], "pose y"), f.number(p[2], "pose yaw")});
      }
      for (const auto& o : out)
        if (o.name == s.name) f.fail(c["name"], what + ": duplicate case '" + s.name + "'");
      out.push_back(std::move(s));
      continue;
    }
    const YAML::Node& w = c["waypoints"];
    if (!w.IsSequence()) f.fail(w, what + "[" + s.name + "].waypoints: expected [[x, y], ...]");
    for (const auto& p : w) {
      if (!p.IsSequence() || p.size() != 2)
        f.fail(p, what + "[" + s.name + "].waypoints: expected [x, y]");
      s.waypoints.emplace_back(f.number(p[0], "waypoint x"), f.number(p[1], "waypoint y"));
    }
    if (c["order"])
      s.order = static_cast<int>(f.integer(c["order"], what + "[" + s.name + "].order", 2, 8));
    if (s.waypoints.size() < static_cast<std::size_t>(s.order))
      f.fail(w, what + "[" + s.name + "]: need at least 'order' (" + std::to_string(s.order) +
                    ") waypoints");
    for (const auto& o : out)
      if (o.name == s.name) f.fail(c["name"], what + ": duplicate case '" + s.name + "'");
    out.push_back(std::move(s));
  }
  return out;
}
}  // namespace

std::string TuningConfig::defaultPath() {
  return FuzzyController::configPath("tuning/default.yaml");
}

TuningConfig TuningConfig::fromYamlFile(const std::string& path) {
  return fromYamlString(readWholeFile(path), path);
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
  const YamlFile f(file, root);
  f.requireMap(root, "tuning config",
               {"fuzzy", "base_gains", "lookahead", "genes", "ga", "simulation", "cost", "training",
                "held_out", "validation", "controller", "groups", "membership", "rules"});
  TuningConfig c;
  c.source = file;
  if (root["controller"]) {
    c.controller = f.string(root["controller"], "controller");
    if (tunableParameterNames(c.controller).empty())
      f.fail(root["controller"],
             "controller: '" + c.controller + "' (fuzzy, fuzzy_ff, pure_pursuit, kanayama)");
  }
  if (const YAML::Node g = root["groups"]) {
    f.requireMap(g, "groups", {"scaling", "membership", "rules"});
    if (g["scaling"]) c.groups.scaling = f.boolean(g["scaling"], "groups.scaling");
    if (g["membership"]) c.groups.membership = f.boolean(g["membership"], "groups.membership");
    if (g["rules"]) c.groups.rules = f.boolean(g["rules"], "groups.rules");
  }
  if (const YAML::Node m = root["membership"]) {
    f.requireMap(m, "membership", {"bits", "min", "max", "variables"});
    if (m["bits"])
      c.groups.membershipBits = static_cast<int>(f.integer(m["bits"], "membership.bits", 1, 16));
    if (m["min"]) c.groups.gapMin = f.number(m["min"], "membership.min");
    if (m["max"]) c.groups.gapMax = f.number(m["max"], "membership.max");
    if (!(c.groups.gapMin > 0 && c.groups.gapMin < c.groups.gapMax))
      f.fail(m, "membership: need 0 < min < max");
    if (m["variables"]) {
      c.groups.membershipVariables.clear();
      if (!m["variables"].IsSequence()) f.fail(m["variables"], "membership.variables: a list");
      for (const auto& v : m["variables"])
        c.groups.membershipVariables.push_back(f.string(v, "membership.variables[]"));
    }
  }
  if (const YAML::Node r = root["rules"]) {
    f.requireMap(r, "rules", {"symmetric"});
    if (r["symmetric"]) c.groups.symmetricRules = f.boolean(r["symmetric"], "rules.symmetric");
  }
  if (root["fuzzy"]) c.fuzzyFile = f.resolve(f.string(root["fuzzy"], "fuzzy"));
  if (root["base_gains"]) c.baseGainsFile = f.resolve(f.string(root["base_gains"], "base_gains"));
  if (root["lookahead"]) {
    c.lookahead = f.number(root["lookahead"], "lookahead");
    if (!(c.lookahead > 0)) f.fail(root["lookahead"], "lookahead must be > 0");
  }
  if (!root["genes"]) f.fail(root, "missing 'genes'");
  auto parseFor = [&](const std::string& ctrl, const YAML::Node& list) {
    std::vector<GeneSpec> genes = GaConfig::parseGenes(list, file);
    const auto& names = tunableParameterNames(ctrl);
    if (names.empty()) f.fail(list, "genes: unknown controller '" + ctrl + "'");
    for (std::size_t i = 0; i < genes.size(); ++i) {
      if (std::find(names.begin(), names.end(), genes[i].name) == names.end()) {
        std::string known;
        for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
        f.fail(list[i],
               "genes: '" + genes[i].name + "' is not a parameter of " + ctrl + " (" + known + ")");
      }
      if (!(genes[i].lower > 0))
        f.fail(list[i], "genes[" + genes[i].name + "]: parameters must stay > 0 (min > 0)");
    }
    c.controllerGenes[ctrl] = std::move(genes);
  };
  if (root["genes"].IsMap()) {
    for (const auto& kv : root["genes"]) parseFor(kv.first.Scalar(), kv.second);
  } else {
    parseFor(c.controller, root["genes"]);
  }
  if (!c.controllerGenes.count(c.controller))
    f.fail(root["genes"], "genes: none for controller '" + c.controller + "'");
  c.genes = c.controllerGenes[c.controller];
  if (root["ga"]) c.ga = GaConfig::parseParams(root["ga"], file);
  if (const YAML::Node s = root["simulation"]) {
    f.requireMap(s, "simulation",
                 {"rate", "reference_speed", "timeout_factor", "timeout_slack", "goal_tolerance",
                  "yaw_tolerance", "disturbances", "abort_cross_track", "abort_stall_time"});
    if (s["disturbances"]) {
      c.disturbances = f.string(s["disturbances"], "simulation.disturbances");
      if (c.disturbances != "ideal" && c.disturbances != "realistic")
        c.disturbances = f.resolve(c.disturbances);
    }
    auto pos = [&](const char* key, double& dst, double lo) {
      if (!s[key]) return;
      dst = f.number(s[key], std::string("simulation.") + key);
      if (!(dst > lo)) f.fail(s[key], std::string("simulation.") + key + ": out of range");
    };
    pos("rate", c.sim.rate, 0.0);
    pos("reference_speed", c.sim.referenceSpeed, 0.0);
    pos("timeout_factor", c.sim.timeoutFactor, 0.999999);
    pos("timeout_slack", c.sim.timeoutSlack, -1e-12);
    pos("goal_tolerance", c.sim.goalPositionTolerance, 0.0);
    pos("yaw_tolerance", c.sim.goalYawTolerance, 0.0);
    pos("abort_cross_track", c.sim.abortCrossTrack, 0.0);
    pos("abort_stall_time", c.sim.abortStallTime, 0.0);
  }
  if (const YAML::Node w = root["cost"]) {
    f.requireMap(w, "cost",
                 {"wheel_speed", "cross_track", "max_cross_track", "time", "collision", "timeout",
                  "not_reached", "remaining", "objective"});
    if (w["objective"]) {
      const std::string obj = f.string(w["objective"], "cost.objective");
      if (obj == "composite")
        c.cost.objective = CostObjective::kComposite;
      else if (obj == "wheel_speed")
        c.cost.objective = CostObjective::kWheelSpeed;
      else
        f.fail(w["objective"], "cost.objective: composite or wheel_speed");
    }
    const std::pair<const char*, double*> keys[] = {
        {"wheel_speed", &c.cost.wheelSpeed},        {"cross_track", &c.cost.crossTrack},
        {"max_cross_track", &c.cost.maxCrossTrack}, {"time", &c.cost.time},
        {"collision", &c.cost.collision},           {"timeout", &c.cost.timeout},
        {"not_reached", &c.cost.notReached},        {"remaining", &c.cost.remaining}};
    for (const auto& [key, dst] : keys) {
      if (!w[key]) continue;
      if (std::string(key) == "objective") continue;
      *dst = f.number(w[key], std::string("cost.") + key);
      if (*dst < 0) f.fail(w[key], std::string("cost.") + key + ": must be >= 0");
    }
  }
  if (!root["training"]) f.fail(root, "missing 'training'");
  c.training = parseCases(f, root["training"], "training");
  if (c.training.empty()) f.fail(root["training"], "training: no cases");
  if (root["held_out"]) c.heldOut = parseCases(f, root["held_out"], "held_out");
  if (root["validation"]) c.validation = parseCases(f, root["validation"], "validation");
  return c;
}

std::vector<TrackingCase> loadTrackingCases(const std::vector<TrackingCaseSpec>& specs) {
  std::map<std::string, std::shared_ptr<const Scene>> scenes;
  std::vector<TrackingCase> out;
  for (const auto& s : specs) {
    auto& scene = scenes[s.scene + "|" + s.footprint];
    if (!scene) {
      Scene sc = loadScene(s.scene);
      if (const auto r = rectangleOf(s.footprint))
        sc.robot.footprint = Polygon::rectangle(r->first, r->second);
      else if (!s.footprint.empty())
        sc.robot.footprint = loadFootprint(s.footprint);
      scene = std::make_shared<const Scene>(std::move(sc));
    }
    ReferencePath path = [&] {
      try {
        if (!s.poses.empty()) return ReferencePath(s.poses);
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
