// wmrnav track SCENE: plan (A*), smooth (B-spline, footprint-verified), track (fuzzy / pure
// pursuit / Kanayama) — the paper's whole chain. Prints the metrics; writes JSON and a picture.
#include <cstdio>
#include <optional>

#include "Command.h"
#include "Report.h"
#include "SceneOptions.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/Gains.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/Limits.h"
#include "wmrnav/pipeline/Pipeline.h"
#include "wmrnav/robot/DisturbanceProfile.h"

namespace {
using namespace wmrnav;

std::function<int()> setupTrack(CLI::App& app) {
  struct Opts {
    cli::SceneOptions scene;
    std::string planner = "astar";
    double time = 10.0;
    int order = 3;
    bool noSmooth = false;
    std::string controller = "fuzzy";
    std::string gains, params, json, png;
    std::string disturbances = "ideal";
    // 600 s: the clearance floor's detours (docs/clearance.md, "Known limits") make the Bench-MR
    // warehouse #0 path 176 m, which the warehouse robot drives in ~355 s of simulated time.
    double rate = 50.0, timeout = 600.0;
    double margin = PipelineOptions{}.safetyMargin;
    double keepClearance = BSplineSmootherOptions{}.keepClearance;
    std::string anyAngle = "on";
    CLI::Option* anyAngleOpt = nullptr;
    std::optional<double> clearanceWeight;
  };
  auto o = std::make_shared<Opts>();
  o->scene.add(app);
  app.add_option("--planner", o->planner, "astar or a registered OMPL planner name")
      ->capture_default_str();
  app.add_option("--time", o->time,
                 "planning time limit [s] for planning as a whole (margin attempts share it)")
      ->check(cli::numberIn(1e-6, limits::kMaxTimeLimit, "s"))
      ->capture_default_str();
  app.add_option("--margin", o->margin,
                 "plan and smooth with the footprint grown by this safety margin [m]; smaller "
                 "margins are tried within --time when none fits (printed)")
      ->check(cli::numberIn(0.0, limits::kMaxMargin, "m"))
      ->capture_default_str();
  app.add_option("--order", o->order, "B-spline order k (3: the paper, 4: continuous curvature)")
      ->check(CLI::Range(3, 8))
      ->capture_default_str();
  app.add_flag("--no-smooth", o->noSmooth, "track the raw planner path");
  app.add_option("--keep-clearance", o->keepClearance,
                 "the B-spline keeps this fraction of the raw path's clearance (capped at "
                 "0.3 m); 0 = off (it may graze obstacles)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  auto* cw = app.add_option("--clearance-weight", o->clearanceWeight,
                            "A* clearance cost: extra travel cost near obstacles (0 = shortest "
                            "paths; default: the planner's clearance_weight, docs/clearance.md)")
                 ->check(cli::numberIn(0.0, 100.0));
  app.add_option("--controller", o->controller, "fuzzy, fuzzy_ff, pure_pursuit or kanayama")
      ->check(wmrnav::cli::controllerName())
      ->capture_default_str();
  app.add_option("--gains", o->gains, "fuzzy scaling factors (YAML, e.g. from wmrnav tune)")
      ->check(CLI::ExistingFile);
  app.add_option("--params", o->params,
                 "controller parameter YAML (default: its config/gains file)")
      ->check(CLI::ExistingFile);
  app.add_option(
         "--disturbances", o->disturbances,
         "robot: ideal (kinematic), realistic (config/robots/realistic.yaml) or a profile YAML")
      ->check(CLI::IsMember({"ideal", "realistic"}) | CLI::ExistingFile)
      ->capture_default_str();
  app.add_option("--rate", o->rate, "control rate [Hz] (rate x timeout <= 1e7 steps)")
      ->check(cli::numberIn(0.1, 1e5, "Hz"))
      ->capture_default_str();
  app.add_option("--timeout", o->timeout, "simulated time limit [s] (rate x timeout <= 1e7 steps)")
      ->check(cli::numberIn(1e-3, 1e6, "s"))
      ->capture_default_str();
  o->anyAngleOpt = app.add_option("--any-angle", o->anyAngle,
                                  "A*: any-angle shortcuts on the cell lattice (Lazy Theta*, "
                                  "exact footprint line of sight); ignored on the heading lattice")
                       ->check(CLI::IsMember({"on", "off"}))
                       ->capture_default_str();
  app.add_option("--json", o->json, "write the report (paths, metrics, time series) here");
  app.add_option("--png", o->png, "write a picture here");
  return [o, cw]() {
    auto inputs = o->scene.inputFiles();
    if (!o->gains.empty()) inputs.push_back(o->gains);
    checkOutputPath("--json", o->json, inputs);
    checkOutputPath("--png", o->png, inputs);
    if (o->rate * o->timeout > static_cast<double>(kMaxSimSteps))
      throw InvalidArgument("--rate " + cli::num(o->rate) + " Hz x --timeout " +
                            cli::num(o->timeout) + " s is above the limit of 1e7 simulation steps");
    auto scene = std::make_shared<const Scene>(o->scene.load());
    if (!scene->start || !scene->goal)
      throw InvalidArgument(o->scene.scenePath +
                            ": the scene needs a start and a goal (or --start/--goal)");
    auto world = std::make_shared<const CollisionWorld>(*scene);
    cli::checkStartGoal(*scene, *world);
    PipelineOptions po;
    po.planner = o->planner;
    po.planningTime = o->time;
    if (o->clearanceWeight) {
      if (o->planner == "astar" || o->planner == "wmrnav::AStar") {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", *o->clearanceWeight);
        po.plannerParams["clearance_weight"] = buf;
      } else {
        std::fprintf(stderr, "wmrnav: warning: %s applies to wmrnav::AStar only; ignored with %s\n",
                     cw->get_name().c_str(), o->planner.c_str());
      }
    }
    po.smooth = !o->noSmooth;
    po.smoother.order = o->order;
    po.smoother.keepClearance = o->keepClearance;
    po.controller = o->controller;
    if (!o->gains.empty()) po.gains = Gains::fromYamlFile(o->gains);
    po.controllerParams = o->params;
    po.sim.disturbances.apply(DisturbanceProfile::named(
        o->disturbances, FuzzyController::configPath("robots/realistic.yaml")));
    po.sim.rate = o->rate;
    po.sim.timeout = o->timeout;
    po.safetyMargin = o->margin;
    if (o->planner == "astar" || o->planner == "wmrnav::AStar")
      po.plannerParams["any_angle"] = o->anyAngle == "on" ? "1" : "0";
    else if (o->anyAngleOpt->count() > 0)
      std::fprintf(stderr,
                   "wmrnav: warning: --any-angle applies to wmrnav::AStar only; ignored "
                   "with %s\n",
                   o->planner.c_str());
    po.recordExpanded = !o->png.empty();
    const PipelineResult r = runPipeline(scene, po, world);
    cli::printPipelineSummary(*scene, r);
    if (!r.plannerChoices.empty()) std::printf("lattice     %s\n", r.plannerChoices.c_str());
    if (!o->json.empty()) cli::writePipelineJson(o->json, *scene, r);
    if (!o->png.empty()) cli::renderPipeline(o->png, *scene, r);
    if (!r.solved()) return 1;
    return r.tracking && r.tracking->metrics.success ? 0 : 1;
  };
}

WMRNAV_COMMAND("track", "Plan, smooth and track on a scene; print metrics, write JSON and PNG",
               setupTrack);
}  // namespace
