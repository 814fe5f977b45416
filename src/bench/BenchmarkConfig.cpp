#include "wmrnav/bench/BenchmarkConfig.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <system_error>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Angle.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/Limits.h"
#include "wmrnav/core/Yaml.h"
#include "wmrnav/scene/MovingAi.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/scene/YamlSceneLoader.h"

namespace fs = std::filesystem;

namespace wmrnav {

namespace {

/// [x, y, yaw] or [x, y] (yaw 0), yaw wrapped to (-pi, pi].
Pose2 readPose(const YamlFile& r, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence() || (n.size() != 3 && n.size() != 2))
    r.fail(n, what + ": expected [x, y, yaw] (or [x, y])");
  const double yaw = n.size() == 3 ? r.number(n[2], what + " yaw") : 0.0;
  return {r.number(n[0], what + " x"), r.number(n[1], what + " y"), wrapAngle(yaw)};
}

std::string scalarText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// One footprint parser for scenes and bench configs (scene/YamlSceneLoader.h); a path here
// also expands ${VAR} and resolves against the config's folder.
Polygon readFootprint(const YamlFile& r, const YAML::Node& n) {
  if (n.IsScalar() && n.Scalar() != "point" && !parseRectangleSpec(n.Scalar())) {
    const std::string p = r.filePath(n, "footprint");
    try {
      return loadFootprint(p);
    } catch (const ParseError&) {
      throw;
    } catch (const Error& e) {
      r.fail(n, "footprint '" + p + "': " + e.what());
    }
  }
  return footprintFromYaml(n, r.path(), "footprint");
}

void checkPose(const YamlFile& r, const YAML::Node& n, const CollisionWorld& world, const Pose2& p,
               const std::string& what) {
  if (!world.isValid(p))
    r.fail(n, what + " (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                  std::to_string(p.yaw) + ") is out of bounds or in collision");
}

BenchmarkSceneConfig readScene(const YamlFile& r, const YAML::Node& n, std::size_t index) {
  const std::string what = "scenes[" + std::to_string(index) + "]";
  r.requireMap(n, what,
               {"file", "name", "footprint", "state_space", "goal_threshold", "queries",
                "movingai_scenarios"});
  if (!n["file"]) r.fail(n, what + ": missing 'file'");
  BenchmarkSceneConfig sc;
  sc.file = r.filePath(n["file"], what + ".file");
  std::error_code ec;  // the non-throwing form: a name too long for the OS is "no such file"
  if (!fs::exists(sc.file, ec)) r.fail(n["file"], what + ".file: no such file '" + sc.file + "'");
  sc.scene = loadScene(sc.file);
  sc.name = n["name"] ? r.string(n["name"], what + ".name") : sc.scene.name;
  if (sc.name.empty()) sc.name = fs::path(sc.file).stem().string();
  if (n["footprint"]) sc.scene.robot.footprint = readFootprint(r, n["footprint"]);
  if (n["state_space"]) {
    const std::string s = r.string(n["state_space"], what + ".state_space");
    if (s != "se2" && s != "realvector")
      r.fail(n["state_space"], what + ".state_space: expected se2 or realvector, got '" + s + "'");
    sc.realVector = s == "realvector";
  }
  if (n["goal_threshold"]) {
    sc.goalThreshold = r.number(n["goal_threshold"], what + ".goal_threshold");
    if (sc.goalThreshold <= 0) r.fail(n["goal_threshold"], what + ".goal_threshold: must be > 0");
  }
  if (const auto why = sc.scene.invalidReason(); !why.empty())
    r.fail(n, what + ": scene '" + sc.name + "': " + why);
  const CollisionWorld world(sc.scene);

  if (const auto& qs = n["queries"]) {
    if (!qs.IsSequence()) r.fail(qs, what + ".queries: expected a list");
    for (std::size_t i = 0; i < qs.size(); ++i) {
      const std::string qw = what + ".queries[" + std::to_string(i) + "]";
      r.requireMap(qs[i], qw, {"start", "goal"});
      if (!qs[i]["start"] || !qs[i]["goal"]) r.fail(qs[i], qw + ": needs start and goal");
      BenchmarkQuery q{readPose(r, qs[i]["start"], qw + ".start"),
                       readPose(r, qs[i]["goal"], qw + ".goal"),
                       "q" + std::to_string(sc.queries.size())};
      checkPose(r, qs[i]["start"], world, q.start, qw + ".start");
      checkPose(r, qs[i]["goal"], world, q.goal, qw + ".goal");
      sc.queries.push_back(q);
    }
  }
  if (const auto& ms = n["movingai_scenarios"]) {
    const std::string mw = what + ".movingai_scenarios";
    r.requireMap(ms, mw, {"file", "lines"});
    if (!ms["file"] || !ms["lines"] || !ms["lines"].IsSequence())
      r.fail(ms, mw + ": needs file and a list of lines");
    if (!sc.scene.hasGrid()) r.fail(ms, mw + ": the scene has no grid");
    const std::string scen = r.filePath(ms["file"], mw + ".file");
    const auto all = loadMovingAiScenarios(scen);
    for (const auto& ln : ms["lines"]) {
      const int line = static_cast<int>(r.integer(ln, mw + ".lines", 1, 100000000));
      const auto it = std::find_if(all.begin(), all.end(),
                                   [&](const MovingAiQuery& q) { return q.line == line; });
      if (it == all.end())
        r.fail(ln, mw + ": '" + scen + "' has no scenario on line " + std::to_string(line));
      const auto& g = *sc.scene.grid;
      const Eigen::Vector2d s = g.cellCenter(it->startX, it->startY);
      const Eigen::Vector2d t = g.cellCenter(it->goalX, it->goalY);
      BenchmarkQuery q{
          {s.x(), s.y(), 0.0}, {t.x(), t.y(), 0.0}, "scen-line-" + std::to_string(line)};
      checkPose(r, ln, world, q.start, mw + " line " + std::to_string(line) + " start");
      checkPose(r, ln, world, q.goal, mw + " line " + std::to_string(line) + " goal");
      sc.queries.push_back(q);
    }
  }
  if (sc.queries.empty()) {
    if (!sc.scene.start || !sc.scene.goal)
      r.fail(n, what + ": scene '" + sc.name + "' has no start/goal and no queries are given");
    sc.queries.push_back({*sc.scene.start, *sc.scene.goal, "q0"});
    checkPose(r, n, world, sc.queries[0].start, what + " start");
    checkPose(r, n, world, sc.queries[0].goal, what + " goal");
  }
  return sc;
}

}  // namespace

BenchmarkConfig loadBenchmarkConfig(const std::string& path) {
  YAML::Node root;
  try {
    requireRegularFile(path);  // a FIFO would block YAML::LoadFile
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParseError(path, "", "cannot read benchmark config");
  } catch (const YAML::ParserException& e) {
    throw ParseError(
        path, std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1), e.msg);
  }
  const YamlFile r(path, root);
  if (!root.IsMap()) r.fail("expected a mapping at the top level");
  r.requireMap(root, "benchmark config",
               {"name", "time_limit", "memory_limit", "runs", "seed", "planner_configs", "planners",
                "scenes", "tracking"});
  BenchmarkConfig c;
  c.sourcePath = path;
  c.name = root["name"] ? r.string(root["name"], "name") : fs::path(path).stem().string();
  if (const auto& t = root["time_limit"]) {
    c.timeLimits.clear();
    if (t.IsSequence()) {
      for (const auto& v : t) c.timeLimits.push_back(r.number(v, "time_limit"));
    } else {
      c.timeLimits.push_back(r.number(t, "time_limit"));
    }
    if (c.timeLimits.empty()) r.fail(t, "time_limit: empty list");
    for (double v : c.timeLimits)
      if (!(v > 0 && v <= limits::kMaxTimeLimit)) r.fail(t, "time_limit: must be in (0, 1e6] s");
  }
  if (root["memory_limit"]) {
    c.memoryLimit = r.number(root["memory_limit"], "memory_limit");
    if (c.memoryLimit <= 0) r.fail(root["memory_limit"], "memory_limit: must be > 0");
  }
  if (root["runs"]) {
    c.runs = static_cast<unsigned>(r.integer(root["runs"], "runs", 1, 1000000));
  }
  if (root["seed"]) {
    // OMPL's RNG::setSeed takes a uint32 and refuses 0.
    c.seed = static_cast<unsigned long>(r.integer(root["seed"], "seed", 1, 4294967295LL));
    c.hasSeed = true;
  }

  const auto& pcs = root["planner_configs"];
  if (!pcs || !pcs.IsMap() || pcs.size() == 0)
    r.fail(pcs ? pcs : root, "planner_configs: expected a non-empty mapping name -> {type: ...}");
  std::vector<BenchmarkPlannerConfig> all;
  for (const auto& kv : pcs) {
    BenchmarkPlannerConfig pc;
    pc.name = r.key(kv.first, "planner_configs");
    if (pc.name.empty() || pc.name.find_first_of(" \t;|") != std::string::npos)
      r.fail(kv.first,
             "planner_configs: name '" + pc.name + "' must be non-empty, no spaces or ;|");
    if (!kv.second.IsMap() || !kv.second["type"])
      r.fail(kv.second, "planner_configs." + pc.name + ": expected a mapping with 'type'");
    for (const auto& p : kv.second) {
      const std::string k = r.key(p.first, "planner_configs." + pc.name);
      if (k == "type")
        pc.type = r.string(p.second, "planner_configs." + pc.name + ".type");
      else
        pc.params[k] = scalarText(p.second);
    }
    all.push_back(std::move(pc));
  }
  if (const auto& sel = root["planners"]) {
    if (!sel.IsSequence()) r.fail(sel, "planners: expected a list of planner_configs names");
    for (const auto& s : sel) {
      const std::string n = r.string(s, "planners");
      const auto it = std::find_if(all.begin(), all.end(),
                                   [&](const BenchmarkPlannerConfig& p) { return p.name == n; });
      if (it == all.end()) r.fail(s, "planners: '" + n + "' is not in planner_configs");
      c.planners.push_back(*it);
    }
  } else {
    c.planners = all;
  }

  const auto& scenes = root["scenes"];
  if (!scenes || !scenes.IsSequence() || scenes.size() == 0)
    r.fail(scenes ? scenes : root, "scenes: expected a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    c.scenes.push_back(readScene(r, scenes[i], i));
    if (!names.insert(c.scenes.back().name).second)
      r.fail(scenes[i], "scenes: duplicate name '" + c.scenes.back().name + "' (set name:)");
  }
  if (const auto& t = root["tracking"]) {
    r.requireMap(t, "tracking",
                 {"path_planner", "plan_time", "controllers", "runs", "wheel_speed_noise",
                  "initial_offset", "plan_inflation"});
    auto& tc = c.tracking;
    tc.enabled = true;
    if (!t["path_planner"]) r.fail(t, "tracking: missing path_planner");
    tc.pathPlanner = r.string(t["path_planner"], "tracking.path_planner");
    if (std::none_of(all.begin(), all.end(),
                     [&](const BenchmarkPlannerConfig& p) { return p.name == tc.pathPlanner; }))
      r.fail(t["path_planner"],
             "tracking.path_planner: '" + tc.pathPlanner + "' is not in planner_configs");
    if (t["plan_time"]) tc.planTime = r.number(t["plan_time"], "tracking.plan_time");
    if (!(tc.planTime > 0 && tc.planTime <= limits::kMaxTimeLimit))
      r.fail(t, "tracking.plan_time: must be in (0, 1e6] s");
    if (const auto& cs = t["controllers"]) {
      if (!cs.IsSequence() || cs.size() == 0) r.fail(cs, "tracking.controllers: expected a list");
      tc.controllers.clear();
      for (const auto& x : cs) tc.controllers.push_back(r.string(x, "tracking.controllers"));
    }
    if (t["runs"]) {
      tc.runs = static_cast<unsigned>(r.integer(t["runs"], "tracking.runs", 1, 1000000));
    }
    if (t["wheel_speed_noise"]) {
      tc.wheelSpeedNoise = r.number(t["wheel_speed_noise"], "tracking.wheel_speed_noise");
      if (tc.wheelSpeedNoise < 0)
        r.fail(t["wheel_speed_noise"], "tracking.wheel_speed_noise: must be >= 0");
    }
    if (t["plan_inflation"]) {
      tc.planInflation = r.number(t["plan_inflation"], "tracking.plan_inflation");
      if (tc.planInflation < 0)
        r.fail(t["plan_inflation"], "tracking.plan_inflation: must be >= 0");
    }
    if (t["initial_offset"])
      tc.initialOffset = readPose(r, t["initial_offset"], "tracking.initial_offset");
  }
  return c;
}

std::vector<BenchmarkTask> benchmarkTasks(const BenchmarkConfig& c) {
  std::vector<BenchmarkTask> t;
  for (std::size_t s = 0; s < c.scenes.size(); ++s)
    for (std::size_t q = 0; q < c.scenes[s].queries.size(); ++q)
      for (std::size_t l = 0; l < c.timeLimits.size(); ++l)
        for (std::size_t p = 0; p < c.planners.size(); ++p) t.push_back({s, q, l, p});
  return t;
}

std::vector<BenchmarkTask> shardTasks(const std::vector<BenchmarkTask>& tasks, unsigned index,
                                      unsigned count) {
  if (count == 0 || index >= count)
    throw InvalidArgument("shard " + std::to_string(index) + "/" + std::to_string(count) +
                          ": expected 0 <= index < count");
  std::vector<BenchmarkTask> out;
  for (std::size_t k = index; k < tasks.size(); k += count) out.push_back(tasks[k]);
  return out;
}

}  // namespace wmrnav
