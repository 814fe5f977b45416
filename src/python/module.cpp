// Python bindings (module wmrnav._wmrnav; the package wmrnav/__init__.py is the public face).
// Thin glue over the library's entry points: loadScene, runPipeline (plan), simulateTrace
// (track), FuzzyTuner (tune), PlannerRegistry / ControllerRegistry. Arrays cross as numpy copies;
// the GIL is released while C++ plans, tracks or tunes. Docs: docs/python.md.
#include <ompl/util/Console.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <exception>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/control/ControllerRegistry.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/Gains.h"
#include "wmrnav/control/ReferencePath.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/core/DataDir.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/metrics/PathMetrics.h"
#include "wmrnav/ompl/PlannerRegistry.h"
#include "wmrnav/pipeline/Pipeline.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/tuning/FuzzyTuner.h"
#include "wmrnav/tuning/TuningConfig.h"

namespace py = pybind11;
using namespace pybind11::literals;  // "key"_a = value: a dict entry
using namespace wmrnav;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

Array posesToArray(const std::vector<Pose2>& poses) {
  Array a({static_cast<py::ssize_t>(poses.size()), static_cast<py::ssize_t>(3)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    m(i, 0) = poses[i].x;
    m(i, 1) = poses[i].y;
    m(i, 2) = poses[i].yaw;
  }
  return a;
}

Array pointsToArray(const std::vector<Eigen::Vector2d>& pts) {
  Array a({static_cast<py::ssize_t>(pts.size()), static_cast<py::ssize_t>(2)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    m(i, 0) = pts[i].x();
    m(i, 1) = pts[i].y();
  }
  return a;
}

std::vector<Pose2> arrayToPoses(const py::handle& obj, const std::string& what) {
  Array a;
  try {
    a = py::cast<Array>(obj);
  } catch (const py::cast_error&) {
    throw InvalidArgument(what + ": expected an N x 3 array of (x, y, yaw)");
  }
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw InvalidArgument(what + ": expected an N x 3 array of (x, y, yaw), got shape " +
                          std::string(py::str(a.attr("shape"))));
  std::vector<Pose2> out;
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < r.shape(0); ++i) {
    if (!std::isfinite(r(i, 0)) || !std::isfinite(r(i, 1)) || !std::isfinite(r(i, 2)))
      throw InvalidArgument(what + ": row " + std::to_string(i) + " is not finite");
    out.emplace_back(r(i, 0), r(i, 1), r(i, 2));
  }
  return out;
}

Pose2 toPose(const py::handle& obj, const std::string& what) {
  std::vector<double> v;
  try {
    v = py::cast<std::vector<double>>(obj);
  } catch (const py::cast_error&) {
    throw InvalidArgument(what + ": expected (x, y, yaw)");
  }
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw InvalidArgument(what + ": expected three finite numbers (x, y, yaw)");
  return Pose2(v[0], v[1], v[2]);
}

py::object poseOrNone(const std::optional<Pose2>& p) {
  if (!p) return py::none();
  return py::make_tuple(p->x, p->y, p->yaw);
}

py::dict metricsDict(const PathMetrics& m) {
  return py::dict("states"_a = m.states, "length"_a = m.length, "max_curvature"_a = m.maxCurvature,
                  "normalized_curvature"_a = m.normalizedCurvature, "aol"_a = m.aol,
                  "cusps"_a = m.cusps, "smoothness"_a = m.smoothness,
                  "min_clearance"_a = m.minClearance, "mean_clearance"_a = m.meanClearance,
                  "median_clearance"_a = m.medianClearance, "max_clearance"_a = m.maxClearance,
                  "collides"_a = m.collides);
}

py::dict trackingMetricsDict(const TrackingMetrics& m) {
  return py::dict("success"_a = m.success, "goal_reached"_a = m.goalReached,
                  "collided"_a = m.collided, "left_bounds"_a = m.leftBounds,
                  "timed_out"_a = m.timedOut, "time_to_goal"_a = m.timeToGoal,
                  "collision_time"_a = m.collisionTime, "rms_cross_track"_a = m.rmsCrossTrack,
                  "max_cross_track"_a = m.maxCrossTrack, "rms_heading_error"_a = m.rmsHeadingError,
                  "rms_wheel_speed_error"_a = m.rmsWheelSpeedError,
                  "control_effort"_a = m.controlEffort, "rms_jerk"_a = m.rmsJerk,
                  "path_length"_a = m.pathLength, "final_position_error"_a = m.finalPositionError,
                  "final_yaw_error"_a = m.finalYawError, "steps"_a = m.steps);
}

// A dict of named values onto setters (aliases share one); an unknown key is an InvalidArgument
// "<what>: unknown name 'k' (known: ...)" listing each setter's first name.
using NamedSetter = std::pair<std::vector<const char*>, std::function<void(const py::handle&)>>;
void applyNamed(const py::dict& d, const std::string& what,
                const std::vector<NamedSetter>& setters) {
  for (auto [k, v] : d) {
    const std::string key = py::cast<std::string>(k);
    const NamedSetter* hit = nullptr;
    for (const auto& s : setters)
      for (const char* name : s.first)
        if (key == name) hit = &s;
    if (!hit) {
      std::string known;
      for (const auto& s : setters) known += (known.empty() ? "" : ", ") + std::string(s.first[0]);
      throw InvalidArgument(what + ": unknown name '" + key + "' (known: " + known + ")");
    }
    hit->second(v);
  }
}

std::function<void(const py::handle&)> setDouble(double& dst) {
  return [&dst](const py::handle& v) { dst = py::cast<double>(v); };
}

Gains gainsFrom(const py::handle& obj) {
  if (py::isinstance<py::str>(obj)) return Gains::fromYamlFile(py::cast<std::string>(obj));
  if (!py::isinstance<py::dict>(obj))
    throw InvalidArgument("gains: expected a dict {K_d: .., K_theta: ..} or a YAML file path");
  Gains g;
  // Each gain by its file name (K_d) or the same without the underscore (Kd).
  std::vector<std::string> aliases;
  for (const auto& field : Gains::kFields) {
    aliases.push_back(field.first);
    aliases.back().erase(1, 1);
  }
  std::vector<NamedSetter> setters;
  for (std::size_t i = 0; i < std::size(Gains::kFields); ++i)
    setters.push_back(
        {{Gains::kFields[i].first, aliases[i].c_str()}, setDouble(g.*Gains::kFields[i].second)});
  applyNamed(py::cast<py::dict>(obj), "gains", setters);
  if (std::string r = g.invalidReason(); !r.empty()) throw InvalidArgument("gains: " + r);
  return g;
}

py::dict gainsDict(const Gains& g) {
  py::dict d;
  for (const auto& [name, member] : Gains::kFields) d[name] = g.*member;
  return d;
}

std::string paramValue(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return py::cast<bool>(v) ? "1" : "0";
  return py::cast<std::string>(py::str(v));
}

std::shared_ptr<Scene> loadSceneWith(const std::string& path, const py::kwargs& kw) {
  static const std::set<std::string> known = {"start",        "goal",      "footprint",
                                              "wheel_radius", "half_axle", "max_wheel_speed",
                                              "resolution",   "threshold", "unknown_free"};
  for (auto [k, v] : kw)
    if (!known.count(py::cast<std::string>(k))) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      throw InvalidArgument("load_scene: unknown override '" + py::cast<std::string>(k) +
                            "' (known: " + list + ")");
    }
  LoadOptions lo;
  if (kw.contains("resolution")) lo.imageResolution = py::cast<double>(kw["resolution"]);
  if (kw.contains("threshold")) lo.imageThreshold = py::cast<double>(kw["threshold"]);
  if (kw.contains("unknown_free")) lo.unknownIsOccupied = !py::cast<bool>(kw["unknown_free"]);
  Scene s;
  {
    py::gil_scoped_release nogil;
    s = loadScene(path, lo);
  }
  if (kw.contains("start")) s.start = toPose(kw["start"], "start");
  if (kw.contains("goal")) s.goal = toPose(kw["goal"], "goal");
  if (kw.contains("footprint")) {
    py::object f = kw["footprint"];
    if (py::isinstance<py::str>(f)) {
      s.robot.footprint = footprintFromSpec(py::cast<std::string>(f));  // file, LxW or "point"
    } else {
      const auto pts = py::cast<std::vector<std::vector<double>>>(f);
      if (pts.size() == 1 && pts[0].size() == 2)
        s.robot.footprint = Polygon::rectangle(pts[0][0], pts[0][1]);
      else {
        std::vector<Eigen::Vector2d> v;
        for (const auto& p : pts) {
          if (p.size() != 2) throw InvalidArgument("footprint: expected [[x, y], ...]");
          v.emplace_back(p[0], p[1]);
        }
        s.robot.footprint = Polygon(v);
      }
    }
  }
  if (kw.contains("wheel_radius")) s.robot.wheelRadius = py::cast<double>(kw["wheel_radius"]);
  if (kw.contains("half_axle")) s.robot.halfAxle = py::cast<double>(kw["half_axle"]);
  if (kw.contains("max_wheel_speed"))
    s.robot.maxWheelSpeed = py::cast<double>(kw["max_wheel_speed"]);
  if (std::string r = s.invalidReason(); !r.empty()) throw InvalidArgument(path + ": " + r);
  return std::make_shared<Scene>(std::move(s));
}

// plan(smooth=...): "bspline" smooths; None, False or "none" does not.
bool smoothArg(const py::object& smooth) {
  if (smooth.is_none() || (py::isinstance<py::bool_>(smooth) && !py::cast<bool>(smooth)))
    return false;
  if (py::isinstance<py::str>(smooth)) {
    const std::string name = py::cast<std::string>(smooth);
    if (name == "bspline" || name == "none") return name == "bspline";
  }
  throw InvalidArgument("smooth: expected \"bspline\" or None, got " +
                        std::string(py::repr(smooth)));
}

py::dict planImpl(const std::shared_ptr<Scene>& sceneIn, const std::string& planner,
                  const py::object& smooth, double time, const py::object& start,
                  const py::object& goal, const py::dict& params, double margin, int order,
                  bool recordExpanded) {
  auto scene = std::make_shared<Scene>(*sceneIn);
  if (!start.is_none()) scene->start = toPose(start, "start");
  if (!goal.is_none()) scene->goal = toPose(goal, "goal");
  PipelineOptions o;
  o.planner = planner;
  o.planningTime = time;
  o.safetyMargin = margin;
  o.track = false;
  o.smooth = smoothArg(smooth);
  o.smoother.order = order;
  o.recordExpanded = recordExpanded;
  for (auto [k, v] : params) o.plannerParams[py::cast<std::string>(k)] = paramValue(v);
  PipelineResult r;
  {
    py::gil_scoped_release nogil;
    r = runPipeline(scene, o);
  }
  py::dict d;
  d["status"] = r.status.asString();
  d["solved"] = r.solved();
  d["planner"] = r.plannerName;
  d["safety_margin"] = r.safetyMargin;
  d["attempts"] = r.planningAttempts;
  d["expansions"] = r.expansions;
  d["raw_path"] = posesToArray(r.rawPath);
  d["smoothed_path"] = r.smoothing ? py::object(posesToArray(r.smoothing->path)) : py::none();
  py::dict metrics;
  if (r.solved()) metrics["raw"] = metricsDict(r.rawMetrics);
  if (r.smoothing) metrics["smoothed"] = metricsDict(r.smoothedMetrics);
  d["metrics"] = metrics;
  py::dict timing;
  timing["planning"] = r.planningTimeSeconds;
  timing["smoothing"] = r.smoothing ? r.smoothing->timeSeconds : 0.0;
  d["timing"] = timing;
  if (r.smoothing) {
    py::dict sm;
    sm["valid"] = r.smoothing->valid;
    sm["margin"] = r.smoothingMargin;
    sm["max_curvature"] = r.smoothing->maxCurvature;
    sm["curvature_limit"] = r.curvatureLimit;
    sm["curvature_limit_exceeded"] = r.smoothing->curvatureLimitExceeded;
    sm["repairs"] = r.smoothing->repairs;
    d["smoothing"] = sm;
  } else {
    d["smoothing"] = py::none();
  }
  d["expanded_cells"] = pointsToArray(r.expandedCells);
  d["expanded_cell_size"] = r.expandedCellSize;
  return d;
}

py::dict trackImpl(const std::shared_ptr<Scene>& scene, const py::object& pathObj,
                   const std::string& controllerName, const py::object& gains,
                   const py::object& disturbances, double rate, const py::object& timeout,
                   const py::object& start) {
  const std::vector<Pose2> path = arrayToPoses(pathObj, "path");
  if (path.size() < 2) throw InvalidArgument("path: need at least 2 poses");
  const Pose2 goal = scene->goal ? *scene->goal : path.back();
  const std::vector<Pose2> ref = trackingReference(path, goal);
  if (ref.size() < 2) throw InvalidArgument("path: need at least 2 distinct positions");
  std::unique_ptr<Controller> controller =
      ControllerRegistry::instance().create(controllerName, scene->robot);
  if (!gains.is_none()) {
    auto* fuzzy = dynamic_cast<FuzzyController*>(controller.get());
    if (!fuzzy)
      throw InvalidArgument("gains: apply to the fuzzy controller only, not '" + controllerName +
                            "'");
    fuzzy->setGains(gainsFrom(gains));
  }
  SimOptions sim;
  sim.rate = rate;
  if (!timeout.is_none()) sim.timeout = py::cast<double>(timeout);
  if (!start.is_none()) sim.start = toPose(start, "start");
  if (!disturbances.is_none()) {
    auto& dist = sim.disturbances;
    applyNamed(py::cast<py::dict>(disturbances), "disturbances",
               {{{"seed"}, [&](const py::handle& v) { dist.seed = py::cast<std::uint64_t>(v); }},
                {{"wheel_speed_noise"}, setDouble(dist.wheelSpeedNoise)},
                {{"slip"}, setDouble(dist.slip)},
                {{"initial_offset"},
                 [&](const py::handle& v) {
                   dist.initialOffset = toPose(v, "disturbances.initial_offset");
                 }},
                {{"initial_position_std"}, setDouble(dist.initialPositionStd)},
                {{"initial_yaw_std"}, setDouble(dist.initialYawStd)}});
  }
  SimResult res;
  {
    py::gil_scoped_release nogil;
    const CollisionWorld world(*scene);
    res = simulateTrace(ReferencePath(ref), *controller, sim, &world);
  }
  const auto n = static_cast<py::ssize_t>(res.trace.size());
  const char* names[] = {"t",
                         "x",
                         "y",
                         "yaw",
                         "u_right",
                         "u_left",
                         "u_right_cmd",
                         "u_left_cmd",
                         "u_right_ideal",
                         "u_left_ideal",
                         "cross_track",
                         "heading_error",
                         "s"};
  py::dict d;
  std::vector<Array> cols;
  for (std::size_t c = 0; c < 13; ++c) cols.emplace_back(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& s = res.trace[static_cast<std::size_t>(i)];
    const double v[13] = {s.t,          s.pose.x,       s.pose.y,     s.pose.yaw, s.applied.uR,
                          s.applied.uL, s.command.uR,   s.command.uL, s.ideal.uR, s.ideal.uL,
                          s.crossTrack, s.headingError, s.s};
    for (std::size_t c = 0; c < 13; ++c) cols[c].mutable_data()[i] = v[c];
  }
  for (std::size_t c = 0; c < 13; ++c) d[names[c]] = cols[c];
  d["reference"] = posesToArray(ref);
  d["final_pose"] = py::make_tuple(res.finalPose.x, res.finalPose.y, res.finalPose.yaw);
  d["metrics"] = trackingMetricsDict(res.metrics);
  d["failure"] = failureReason(res.metrics);
  d["controller"] = controller->name();
  return d;
}

py::dict generationDict(const GenerationStats& g) {
  return py::dict("generation"_a = g.generation, "best_fitness"_a = g.bestFitness,
                  "average_fitness"_a = g.averageFitness, "worst_fitness"_a = g.worstFitness,
                  "best_cost"_a = g.bestCost, "best_ever_fitness"_a = g.bestEverFitness,
                  "best_genes"_a = g.bestGenes, "evaluations"_a = g.evaluations);
}

py::dict tuneImpl(const py::object& configPath, const py::object& generations,
                  const py::object& population, const py::object& seed, const py::object& threads,
                  const py::object& onGeneration) {
  const std::string path =
      configPath.is_none() ? TuningConfig::defaultPath() : py::cast<std::string>(configPath);
  TuningConfig cfg = TuningConfig::fromYamlFile(path);
  if (!generations.is_none()) cfg.ga.generations = py::cast<std::size_t>(generations);
  if (!population.is_none()) cfg.ga.population = py::cast<std::size_t>(population);
  if (!seed.is_none()) cfg.ga.seed = py::cast<std::uint64_t>(seed);
  if (!threads.is_none()) cfg.ga.threads = py::cast<unsigned>(threads);
  std::unique_ptr<FuzzyTuner> tuner;
  GaResult res;
  {
    py::gil_scoped_release nogil;
    tuner = std::make_unique<FuzzyTuner>(cfg);
    BinaryGA::Observer obs;
    if (!onGeneration.is_none())
      obs = [&onGeneration](const GenerationStats& g) {
        py::gil_scoped_acquire gil;
        onGeneration(generationDict(g));  // a Python exception propagates and stops the GA
      };
    res = tuner->run(obs);
  }
  py::dict d;
  d["config"] = path;
  d["best_gains"] = gainsDict(tuner->gainsOf(res.bestGenes));
  d["best_cost"] = res.bestCost;
  d["best_fitness"] = res.bestFitness;
  d["best_generation"] = res.bestGeneration;
  d["evaluations"] = res.evaluations;
  py::list hist;
  for (const auto& g : res.history) hist.append(generationDict(g));
  d["history"] = hist;
  return d;
}

std::vector<std::string> plannerNames() {
  auto& reg = PlannerRegistry::instance();
  reg.loadPlugins();
  return reg.names();
}

std::vector<std::string> controllerNamesAll() {
  auto& reg = ControllerRegistry::instance();
  reg.loadPlugins();
  return reg.names();
}

}  // namespace

PYBIND11_MODULE(_wmrnav, m) {
  m.doc() = "wmrnav: A* planning, B-spline smoothing and GA-tuned fuzzy tracking (C++ core)";
  // Like the CLI: OMPL's info/debug chatter off unless asked for (set_ompl_log_level).
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  // Translators are tried newest first: register the base before the subclasses.
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<ParseError> parseError(m, "ParseError", error.ptr());
  static py::exception<InvalidArgument> invalidArgument(m, "InvalidArgument", error.ptr());
  static py::exception<GeometryError> geometryError(m, "GeometryError", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ParseError& e) {
      PyErr_SetString(parseError.ptr(), e.what());
    } catch (const InvalidArgument& e) {
      PyErr_SetString(invalidArgument.ptr(), e.what());
    } catch (const GeometryError& e) {
      PyErr_SetString(geometryError.ptr(), e.what());
    } catch (const Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });

  py::class_<Scene, std::shared_ptr<Scene>>(m, "Scene")
      .def_readonly("name", &Scene::name)
      .def_readonly("source_path", &Scene::sourcePath)
      .def_property_readonly("bounds",
                             [](const Scene& s) {
                               return py::make_tuple(s.bounds.xmin, s.bounds.ymin, s.bounds.xmax,
                                                     s.bounds.ymax);
                             })
      .def_property_readonly("obstacles",
                             [](const Scene& s) {
                               py::list l;
                               for (const auto& p : s.obstacles) {
                                 std::vector<Eigen::Vector2d> v(p.vertices().begin(),
                                                                p.vertices().end());
                                 l.append(pointsToArray(v));
                               }
                               return l;
                             })
      .def_property_readonly("grid",
                             [](const Scene& s) -> py::object {
                               if (!s.grid) return py::none();
                               py::array_t<std::uint8_t> a({s.grid->height(), s.grid->width()});
                               std::copy(s.grid->data().begin(), s.grid->data().end(),
                                         a.mutable_data());
                               return std::move(a);
                             })
      .def_property_readonly("grid_resolution",
                             [](const Scene& s) -> py::object {
                               return s.grid ? py::cast(s.grid->resolution()) : py::none();
                             })
      .def_property_readonly("grid_origin",
                             [](const Scene& s) -> py::object {
                               if (!s.grid) return py::none();
                               return py::make_tuple(s.grid->origin().x(), s.grid->origin().y());
                             })
      .def_property(
          "start", [](const Scene& s) { return poseOrNone(s.start); },
          [](Scene& s, const py::object& v) {
            s.start = v.is_none() ? std::optional<Pose2>() : toPose(v, "start");
          })
      .def_property(
          "goal", [](const Scene& s) { return poseOrNone(s.goal); },
          [](Scene& s, const py::object& v) {
            s.goal = v.is_none() ? std::optional<Pose2>() : toPose(v, "goal");
          })
      .def_property_readonly("footprint",
                             [](const Scene& s) {
                               std::vector<Eigen::Vector2d> v(s.robot.footprint.vertices().begin(),
                                                              s.robot.footprint.vertices().end());
                               return pointsToArray(v);
                             })
      .def_property_readonly("robot",
                             [](const Scene& s) {
                               py::dict d;
                               d["wheel_radius"] = s.robot.wheelRadius;
                               d["half_axle"] = s.robot.halfAxle;
                               d["max_wheel_speed"] = s.robot.maxWheelSpeed;
                               d["max_wheel_accel"] = s.robot.maxWheelAccel;
                               d["max_curvature"] = s.robot.maxCurvature;
                               return d;
                             })
      .def("__repr__", [](const Scene& s) {
        return "<wmrnav.Scene '" + s.name + "' " + std::to_string(s.obstacles.size()) +
               " obstacles" + (s.grid ? ", grid" : "") + ">";
      });

  m.def("load_scene", &loadSceneWith, py::arg("path"));
  m.def("plan", &planImpl, py::arg("scene"), py::arg("planner"), py::arg("smooth"), py::arg("time"),
        py::arg("start"), py::arg("goal"), py::arg("params"), py::arg("margin"), py::arg("order"),
        py::arg("record_expanded"));
  m.def("track", &trackImpl, py::arg("scene"), py::arg("path"), py::arg("controller"),
        py::arg("gains"), py::arg("disturbances"), py::arg("rate"), py::arg("timeout"),
        py::arg("start"));
  m.def("tune", &tuneImpl, py::arg("config"), py::arg("generations"), py::arg("population"),
        py::arg("seed"), py::arg("threads"), py::arg("on_generation"));
  m.def("planners", &plannerNames);
  m.def("controllers", &controllerNamesAll);
  m.def("share_dir", &shareDir);
  m.def("set_ompl_log_level", [](const std::string& level) {
    static const std::map<std::string, ompl::msg::LogLevel> levels = {
        {"debug", ompl::msg::LOG_DEBUG},
        {"info", ompl::msg::LOG_INFO},
        {"warn", ompl::msg::LOG_WARN},
        {"error", ompl::msg::LOG_ERROR},
        {"none", ompl::msg::LOG_NONE}};
    const auto it = levels.find(level);
    if (it == levels.end())
      throw InvalidArgument("set_ompl_log_level: expected debug, info, warn, error or none, got '" +
                            level + "'");
    ompl::msg::setLogLevel(it->second);
  });
}
