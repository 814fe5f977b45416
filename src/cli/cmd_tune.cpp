// wmrnav tune: the binary GA over the fuzzy tracker's scaling factors (paper sections 4, 6).
// Writes the best gains (config/gains format, loadable by `wmrnav track --gains`) and,
// optionally, the per-generation CSV log (python/plot_ga.py draws it).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "Command.h"
#include "SceneOptions.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/Limits.h"
#include "wmrnav/tuning/FuzzyTuner.h"
#include "wmrnav/tuning/ControllerTuner.h"
#include "wmrnav/tuning/GaConfig.h"
#include "wmrnav/tuning/GaLog.h"

namespace wmrnav::cli {
namespace {

struct TuneOptions {
  std::string config;
  std::optional<std::size_t> generations, population, elitism;
  std::optional<std::uint64_t> seed;
  std::optional<unsigned> threads;
  std::string out, log;
  std::string controller, disturbances;  // overrides of the config's
  std::vector<std::size_t> select;       // checkpoints: validation-selected params per G
  bool quiet = false;
};

std::string clock(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

int run(const TuneOptions& o) {
  const std::string configPath = o.config.empty() ? TuningConfig::defaultPath() : o.config;
  // Checked before the GA runs (minutes): never replace the config, never fail at the end.
  checkOutputPath("--out", o.out, {configPath});
  checkOutputPath("--log", o.log, {configPath, o.out});
  if (!o.log.empty() && o.log == o.out)
    throw InvalidArgument("--log and --out name the same file '" + o.out + "'");
  TuningConfig cfg = TuningConfig::fromYamlFile(configPath);
  if (o.generations) cfg.ga.generations = *o.generations;
  if (o.population) cfg.ga.population = *o.population;
  if (o.elitism) cfg.ga.elitism = *o.elitism;
  if (o.seed) cfg.ga.seed = *o.seed;
  if (o.threads) cfg.ga.threads = *o.threads;
  if (!o.controller.empty()) cfg.selectController(o.controller);
  if (!o.disturbances.empty()) cfg.disturbances = o.disturbances;
  cfg.ga.validate();
  for (std::size_t g : o.select)
    if (g < 1 || g > cfg.ga.generations)
      throw InvalidArgument("--select: checkpoint " + std::to_string(g) + " outside 1.." +
                            std::to_string(cfg.ga.generations));
  const ControllerTuner tuner(cfg);
  if (!o.quiet) std::cerr << "chromosome: " << tuner.space().layout() << "\n";

  std::unique_ptr<AtomicOutputFile> logFile;
  std::unique_ptr<GaCsvLog> log;
  if (!o.log.empty()) {
    logFile = std::make_unique<AtomicOutputFile>(o.log);
    log = std::make_unique<GaCsvLog>(logFile->stream(), tuner.encoding());
  }

  const bool tty = isatty(fileno(stderr)) != 0;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t evaluations = 0;
  const std::size_t G = cfg.ga.generations;
  auto observer = [&](const GenerationStats& s) {
    if (log) log->write(s);
    evaluations += s.evaluations;
    if (o.quiet) return;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = el > 0 ? evaluations / el : 0.0;
    const double eta =
        el / static_cast<double>(s.generation) * static_cast<double>(G - s.generation);
    char line[200];
    if (tty) {
      const int width = 30;
      const int filled = static_cast<int>(width * s.generation / G);
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(width, '.');
      std::snprintf(line, sizeof line, "\r[%s] gen %zu/%zu  best %.5f  %.1f eval/s  ETA %s ",
                    bar.c_str(), s.generation, G, s.bestEverFitness, rate, clock(eta).c_str());
      std::cerr << line << std::flush;
      if (s.generation == G) std::cerr << "\n";
    } else {
      std::snprintf(line, sizeof line,
                    "generation %zu/%zu best %.6f average %.6f worst %.6f cost %.6f "
                    "evaluations %zu (%.1f/s) elapsed %s\n",
                    s.generation, G, s.bestFitness, s.averageFitness, s.worstFitness, s.bestCost,
                    s.evaluations, rate, clock(el).c_str());
      std::cerr << line << std::flush;
    }
  };
  const GaResult r = tuner.run(observer);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  auto header = [&](std::ostream& yaml) {
    yaml << "# Tuned by `wmrnav tune` (binary GA, " << cfg.source << ")\n"
         << "# controller " << cfg.controller << ", disturbances " << cfg.disturbances
         << ", chromosome " << tuner.space().layout() << "\n"
         << "# population " << cfg.ga.population << ", generations " << G << ", seed "
         << cfg.ga.seed << ", elitism " << cfg.ga.elitism << ", mutation "
         << cfg.ga.mutationProbability << " " << toString(cfg.ga.mutationMode) << "\n";
  };
  // Written to a temporary and renamed: an interrupted write never leaves a partial file.
  auto write = [](const std::string& path, const std::string& text) {
    AtomicOutputFile out(path);
    out.stream() << text;
    out.commit();
  };
  std::ostringstream yaml;
  header(yaml);
  yaml << "# best training cost " << r.bestCost << " (fitness " << r.bestFitness
       << "), found in generation " << r.bestGeneration << "\n"
       << tuner.space().paramsYaml(r.bestGenes);
  write(o.out, yaml.str());
  for (std::size_t g : o.select) {
    const ControllerTuner::Selection sel = tuner.select(r, g);
    std::string path = o.out;
    if (path.size() > 5 && path.compare(path.size() - 5, 5, ".yaml") == 0)
      path.resize(path.size() - 5);
    path += "_g" + std::to_string(g) + ".yaml";
    std::ostringstream y;
    header(y);
    y << "# selected on " << (tuner.validation() ? "validation" : "training")
      << " among the best of"
      << " generations 1.." << g << ": generation " << sel.generation << ", training cost "
      << sel.trainingCost << ", validation cost " << sel.validationCost << "\n"
      << tuner.space().paramsYaml(sel.genes);
    write(path, y.str());
    std::printf("selected G=%zu: generation %zu training %.6f validation %.6f -> %s\n", g,
                sel.generation, sel.trainingCost, sel.validationCost, path.c_str());
  }
  if (logFile) logFile->commit();

  std::printf(
      "best cost %.6f fitness %.6f (generation %zu), %zu evaluations in %.1f s "
      "(%.1f/s, %u threads)\n",
      r.bestCost, r.bestFitness, r.bestGeneration, r.evaluations, elapsed,
      elapsed > 0 ? r.evaluations / elapsed : 0.0,
      cfg.ga.threads == 0 ? std::max(1U, std::thread::hardware_concurrency()) : cfg.ga.threads);
  for (std::size_t i = 0; i < r.bestGenes.size(); ++i)
    std::printf("  %s = %.6g\n", tuner.space().genes()[i].name.c_str(), r.bestGenes[i]);
  std::printf("gains written to %s%s%s\n", o.out.c_str(), o.log.empty() ? "" : ", log to ",
              o.log.c_str());
  return 0;
}

WMRNAV_COMMAND(
    "tune",
    "Tune a tracker (fuzzy: scaling factors, membership functions, rules) with the binary GA",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<TuneOptions>();
      sub.add_option("--config", o->config, "tuning config (default config/tuning/default.yaml)");
      sub.add_option("--generations,-G", o->generations, "override ga.generations")
          ->check(integerIn(1, 1000000));
      sub.add_option("--population,-N", o->population, "override ga.population")
          ->check(integerIn(2, 1000000));
      sub.add_option("--elitism", o->elitism, "override ga.elitism")->check(integerIn(0, 1000000));
      sub.add_option("--seed", o->seed, "override ga.seed")
          ->check(integerIn(0, 9223372036854775807LL));
      // The config caps ga.threads at 1024 too; 100000 threads exhaust the PIDs.
      sub.add_option("--threads", o->threads, "override ga.threads (0 = all cores, <= 1024)")
          ->check(integerIn(0, wmrnav::limits::kMaxThreads));
      sub.add_option("--out", o->out, "tuned gains YAML")->required();
      sub.add_option("--controller", o->controller,
                     "override the config's controller (its genes must be listed)")
          ->check(CLI::IsMember({"fuzzy", "fuzzy_ff", "pure_pursuit", "kanayama"}));
      sub.add_option("--disturbances", o->disturbances,
                     "ideal, realistic or a profile YAML (overrides the config)")
          ->check(CLI::IsMember({"ideal", "realistic"}) | CLI::ExistingFile);
      sub.add_option("--select", o->select,
                     "checkpoints G: also write OUT_g<G>.yaml, the validation-selected "
                     "best of generations 1..G")
          ->delimiter(',');
      sub.add_option("--log", o->log, "per-generation CSV");
      sub.add_flag("--quiet,-q", o->quiet, "no progress output");
      return [o] { return run(*o); };
    });

}  // namespace
}  // namespace wmrnav::cli
