// wmrnav tune-eval: tracking metrics and the GA's cost of a controller on the training or
// held-out paths of a tuning config (the numbers behind docs/RESULTS.md).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "Command.h"
#include "wmrnav/control/ControllerFactory.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/tuning/FuzzyTuner.h"

namespace wmrnav::cli {
namespace {

struct EvalOptions {
  std::string config, set = "held_out", controller = "fuzzy", gains, label, csv;
  bool append = false;
};

int run(const EvalOptions& o) {
  const std::string configPath = o.config.empty() ? TuningConfig::defaultPath() : o.config;
  checkOutputPath("--csv", o.csv, {configPath, o.gains});
  TuningConfig cfg = TuningConfig::fromYamlFile(configPath);
  std::vector<std::pair<std::string, TrackingCaseSpec>> specs;
  if (o.set == "training" || o.set == "all")
    for (const auto& s : cfg.training) specs.emplace_back("training", s);
  if (o.set == "held_out" || o.set == "all")
    for (const auto& s : cfg.heldOut) specs.emplace_back("held_out", s);
  if (specs.empty()) throw InvalidArgument("tune-eval: no cases in set '" + o.set + "'");
  if (!o.gains.empty() && o.controller != "fuzzy")
    throw InvalidArgument("tune-eval: --gains applies to the fuzzy controller only");

  const FuzzyTuner tuner(cfg);
  const Gains gains = o.gains.empty() ? tuner.baseGains() : Gains::fromYamlFile(o.gains);
  ControllerMaker make;
  if (o.controller == "fuzzy") {
    make = tuner.fuzzyMaker(gains);
  } else {
    (void)makeController(o.controller, RobotDescription{});  // unknown names fail here
    make = [name = o.controller](const RobotDescription& r) { return makeController(name, r); };
  }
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
               "Evaluate a tracker (fuzzy with --gains, pure_pursuit, kanayama) on a tuning "
               "config's training or held-out paths",
               [](CLI::App& sub) -> std::function<int()> {
                 auto o = std::make_shared<EvalOptions>();
                 sub.add_option("--config", o->config,
                                "tuning config (default config/tuning/default.yaml)");
                 sub.add_option("--set", o->set, "training, held_out or all (default held_out)")
                     ->check(CLI::IsMember({"training", "held_out", "all"}));
                 sub.add_option("--controller", o->controller,
                                "fuzzy, pure_pursuit or kanayama (default fuzzy)");
                 sub.add_option("--gains", o->gains, "gains YAML for the fuzzy controller");
                 sub.add_option("--label", o->label, "row label (default: controller name)");
                 sub.add_option("--csv", o->csv, "write per-path rows to this CSV");
                 sub.add_flag("--append", o->append, "append to --csv instead of replacing it");
                 return [o] { return run(*o); };
               });

}  // namespace
}  // namespace wmrnav::cli
