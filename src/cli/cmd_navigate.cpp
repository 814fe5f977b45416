// wmrnav navigate SCENARIO: the closed navigation loop among moving and unknown obstacles
// (sense, track and predict, replan with D* Lite and the space-time check, track with a fuzzy
// speed governor). Prints a summary; writes JSON, a PNG of the last frame and a GIF animation.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "Command.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/JsonWriter.h"
#include "wmrnav/navigation/DynamicScenario.h"
#include "wmrnav/navigation/NavigationAnimation.h"
#include "wmrnav/navigation/Navigator.h"

namespace {
using namespace wmrnav;

void writeJson(const std::string& file, const DynamicScenario& sc, const NavigatorOptions& no,
               const NavResult& r) {
  std::ofstream out(file);
  if (!out) throw Error("cannot write '" + file + "'");
  JsonWriter j(out);
  j.beginObject();
  j.field("scenario", sc.name).field("source", sc.sourcePath);
  j.field("controller", no.controller).field("seed", static_cast<std::uint64_t>(no.seed));
  j.field("prediction", no.usePrediction);
  j.field("success", r.success).field("collided", r.collided);
  if (!r.success) j.field("reason", r.reason);
  j.field("time_to_goal_s", r.timeToGoal).field("simulated_s", r.time);
  j.field("min_obstacle_distance", r.minObstacleDistance);
  j.field("min_static_distance", r.minStaticDistance);
  j.field("min_moving_distance", r.minMovingDistance);
  j.field("replans", r.replans).field("replan_time_s", r.replanTime);
  j.field("replan_expansions", r.replanExpansions);
  j.field("revealed_obstacles", r.revealed).field("blocked_steps", r.blockedSteps);
  j.field("path_length", r.pathLength).field("steps", r.steps);
  j.field("safety_layer", no.safetyLayer).field("safety_interventions", r.safetyInterventions);
  j.key("notes").beginArray();
  for (const auto& n : r.notes) j.value(n);
  j.endArray();
  j.endObject();
  out << "\n";
}

std::function<int()> setupNavigate(CLI::App& app) {
  struct Opts {
    std::string scenario, controller = "fuzzy", json, png, gif;
    std::uint64_t seed = 1;
    bool noPrediction = false, noSafetyLayer = false;
    double frameInterval = 0.2;
    double timeout = 0.0;
  };
  auto o = std::make_shared<Opts>();
  app.add_option("scenario", o->scenario, "navigation scenario YAML (e.g. maps/dynamic/*.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--controller", o->controller, "fuzzy, pure_pursuit or kanayama")
      ->check(CLI::IsMember({"fuzzy", "pure_pursuit", "kanayama"}))
      ->capture_default_str();
  app.add_option("--seed", o->seed, "seed of the sensor noise and the random walkers")
      ->capture_default_str();
  app.add_flag("--no-prediction", o->noPrediction,
               "baseline: replan on the current sensor picture only (no Kalman prediction)");
  app.add_flag("--no-safety-layer", o->noSafetyLayer,
               "for comparison only: drive the tracker's (governed) command unfiltered");
  app.add_option("--timeout", o->timeout, "simulated time limit [s] (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  app.add_option("--json", o->json, "write the report here");
  app.add_option("--png", o->png, "write a picture of the last moment here");
  app.add_option("--gif", o->gif, "write an animation here (one frame per --frame-interval)");
  app.add_option("--frame-interval", o->frameInterval, "animation frame interval [s]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return [o]() {
    const DynamicScenario sc = loadDynamicScenario(o->scenario);
    NavigatorOptions no;
    no.controller = o->controller;
    no.seed = o->seed;
    no.usePrediction = !o->noPrediction;
    no.safetyLayer = !o->noSafetyLayer;
    no.timeout = o->timeout;
    if (!o->png.empty() || !o->gif.empty()) no.frameInterval = o->frameInterval;
    const NavResult r = navigate(sc, no);
    std::printf("scenario %s, controller %s, seed %llu, prediction %s\n", sc.name.c_str(),
                no.controller.c_str(), static_cast<unsigned long long>(no.seed),
                no.usePrediction ? "on" : "off");
    if (r.success)
      std::printf("success: goal reached in %.2f s\n", r.timeToGoal);
    else
      std::printf("FAILED: %s after %.2f s\n", r.reason.c_str(), r.time);
    std::printf("min obstacle distance %.3f m (static %.3f, moving %.3f), path %.2f m\n",
                r.minObstacleDistance, r.minStaticDistance, r.minMovingDistance, r.pathLength);
    std::printf("replans %d, replanning CPU time %.4f s, unknown obstacles revealed %d\n",
                r.replans, r.replanTime, r.revealed);
    std::printf("safety layer %s: replaced the command in %d of %d steps\n",
                no.safetyLayer ? "on" : "off", r.safetyInterventions, r.steps);
    for (const auto& n : r.notes) std::printf("note: %s\n", n.c_str());
    if (!o->json.empty()) writeJson(o->json, sc, no, r);
    if (!o->png.empty()) writeNavigationPng(sc, r, o->png);
    if (!o->gif.empty()) writeNavigationGif(sc, r, o->gif, o->frameInterval);
    return r.success ? 0 : 1;
  };
}

}  // namespace

WMRNAV_COMMAND("navigate", "closed-loop navigation among moving and unknown obstacles",
               setupNavigate);
