// wmrnav tune-eval: tracking metrics and the GA's cost of a controller on the training or
// held-out paths of a tuning config (the numbers behind docs/RESULTS.md).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "Command.h"
#include "wmrnav/control/ControllerRegistry.h"
#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/control/Simulator.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/robot/DisturbanceProfile.h"
#include "wmrnav/tuning/FuzzyTuner.h"
#include "wmrnav/tuning/TuningConfig.h"

namespace wmrnav::cli {
namespace {

struct EvalOptions {
  std::string config, set = "held_out", controller = "fuzzy", gains, label, csv;
  std::string disturbances, traceDir;
  bool append = false;
};

int run(const EvalOptions& o) {
  const std::string configPath = o.config.empty() ? TuningConfig::defaultPath() : o.config;
  checkOutputPath("--csv", o.csv, {configPath, o.gains});
  TuningConfig cfg = TuningConfig::fromYamlFile(configPath);
  std::vector<std::pair<std::string, TrackingCaseSpec>> specs;
  if (o.set == "training" || o.set == "all")
    for (const auto& s : cfg.training) specs.emplace_back("training", s);
  if (o.set == "validation" || o.set == "all")
    for (const auto& s : cfg.validation) specs.emplace_back("validation", s);
  if (o.set == "held_out" || o.set == "all")
    for (const auto& s : cfg.heldOut) specs.emplace_back("held_out", s);
  if (specs.empty()) throw InvalidArgument("tune-eval: no cases in set '" + o.set + "'");
  if (!o.disturbances.empty()) cfg.disturbances = o.disturbances;
  cfg.sim.disturbances.apply(DisturbanceProfile::named(
      cfg.disturbances, FuzzyController::configPath("robots/realistic.yaml")));
  // Parameters: --gains (alias of --params), else the controller's shipped default file.
  auto& controllers = ControllerRegistry::instance();
  (void)controllers.create(o.controller, RobotDescription{}, o.gains);  // bad names/files fail here
  const ControllerMaker make = [name = o.controller, file = o.gains](const RobotDescription& r) {
    return ControllerRegistry::instance().create(name, r, file);
  };
  const std::string label = o.label.empty() ? o.controller : o.label;

  // Rows go to a temporary (with the existing rows first for --append) renamed onto --csv at
  // the end: a case that fails half-way leaves the old CSV as it was.
  std::unique_ptr<AtomicOutputFile> csvFile;
  std::ostringstream dummy;
  bool header = false;
  if (!o.csv.empty()) {
    const bool existing = std::ifstream(o.csv).good();
    header = !o.append || !existing;
    csvFile = std::make_unique<AtomicOutputFile>(o.csv);
    if (o.append && existing) csvFile->stream() << readWholeFile(o.csv);
  }
  std::ostream& csv = csvFile ? static_cast<std::ostream&>(csvFile->stream()) : dummy;
  if (csvFile) {
    if (header)
      csv << "label,controller,set,case,success,collided,timed_out,time,reference_time,"
             "rms_cross_track,max_cross_track,rms_wheel_speed_error,cost\n";
  }
  std::printf("%-14s %-9s %-16s %4s %9s %10s %10s %10s %9s\n", "label", "set", "case", "ok",
              "time[s]", "rmsXT[m]", "maxXT[m]", "rmsWS[r/s]", "cost");
  double total = 0.0;
  for (const auto& [set, spec] : specs) {
    const TrackingCost tc(loadTrackingCases({spec}), cfg.cost, cfg.sim);
    const CaseOutcome c = tc.evaluate(make).front();
    if (!o.traceDir.empty()) {
      // The same run with its time series (the simulation is deterministic per seed).
      const TrackingCase& tcase = tc.cases().front();
      auto ctrl = make(tcase.robot);
      SimOptions so = tc.simOptions(tcase);
      so.recordTrace = true;
      const SimResult sr = simulateTrace(*tcase.path, *ctrl, so, tcase.world.get());
      const std::string file = o.traceDir + "/" + label + "__" + spec.name + ".csv";
      std::ofstream tr(file);
      if (!tr) throw InvalidArgument("cannot write " + file + " (does --trace-dir exist?)");
      tr << "t,x,y,yaw,s,u_R,u_L,ideal_u_R,ideal_u_L,cmd_u_R,cmd_u_L,cross_track\n";
      for (const TrackingSample& q : sr.trace)
        tr << q.t << ',' << q.pose.x << ',' << q.pose.y << ',' << q.pose.yaw << ',' << q.s << ','
           << q.applied.uR << ',' << q.applied.uL << ',' << q.ideal.uR << ',' << q.ideal.uL << ','
           << q.command.uR << ',' << q.command.uL << ',' << q.crossTrack << '\n';
    }
    const TrackingMetrics& m = c.metrics;
    total += c.cost;
    std::printf("%-14s %-9s %-16s %4s %9.2f %10.4f %10.4f %10.4f %9.4f\n", label.c_str(),
                set.c_str(), spec.name.c_str(),
                m.success    ? "yes"
                : m.collided ? "COL"
                : m.timedOut ? "TO"
                             : "no",
                m.timeToGoal, m.rmsCrossTrack, m.maxCrossTrack, m.rmsWheelSpeedError, c.cost);
    if (csvFile)
      csv << label << ',' << o.controller << ',' << set << ',' << spec.name << ','
          << (m.success ? 1 : 0) << ',' << (m.collided || m.leftBounds ? 1 : 0) << ','
          << (m.timedOut ? 1 : 0) << ',' << m.timeToGoal << ',' << c.referenceTime << ','
          << m.rmsCrossTrack << ',' << m.maxCrossTrack << ',' << m.rmsWheelSpeedError << ','
          << c.cost << '\n';
  }
  if (csvFile) csvFile->commit();
  std::printf("mean cost %.4f over %zu paths\n", total / static_cast<double>(specs.size()),
              specs.size());
  return 0;
}

WMRNAV_COMMAND("tune-eval",
               "Evaluate a tracker (fuzzy, fuzzy_ff, pure_pursuit, kanayama; --params) on a "
               "tuning config's training, validation or held-out paths",
               [](CLI::App& sub) -> std::function<int()> {
                 auto o = std::make_shared<EvalOptions>();
                 sub.add_option("--config", o->config,
                                "tuning config (default config/tuning/default.yaml)");
                 sub.add_option("--set", o->set,
                                "training, validation, held_out or all (default held_out)")
                     ->check(CLI::IsMember({"training", "validation", "held_out", "all"}));
                 sub.add_option("--controller", o->controller,
                                "fuzzy, fuzzy_ff, pure_pursuit or kanayama (default fuzzy)")
                     ->check(wmrnav::cli::controllerName());
                 sub.add_option("--params,--gains", o->gains,
                                "parameter YAML (default: the controller's config/gains file)")
                     ->check(CLI::ExistingFile);
                 sub.add_option("--disturbances", o->disturbances,
                                "ideal, realistic or a profile YAML (overrides the config)")
                     ->check(CLI::IsMember({"ideal", "realistic"}) | CLI::ExistingFile);
                 sub.add_option("--trace-dir", o->traceDir,
                                "write LABEL__CASE.csv time series (wheel speeds, ideal) here")
                     ->check(CLI::ExistingDirectory);
                 sub.add_option("--label", o->label, "row label (default: controller name)");
                 sub.add_option("--csv", o->csv, "write per-path rows to this CSV");
                 sub.add_flag("--append", o->append, "append to --csv instead of replacing it");
                 return [o] { return run(*o); };
               });

}  // namespace
}  // namespace wmrnav::cli
