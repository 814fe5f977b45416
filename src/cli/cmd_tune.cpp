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
  cfg.ga.validate();
  const FuzzyTuner tuner(cfg);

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

  const Gains best = tuner.gainsOf(r.bestGenes);
  std::ostringstream yaml;
  yaml << "# Tuned by `wmrnav tune` (binary GA, " << cfg.source << ")\n"
       << "# population " << cfg.ga.population << ", generations " << G << ", seed " << cfg.ga.seed
       << ", elitism " << cfg.ga.elitism << ", mutation " << cfg.ga.mutationProbability << " "
       << toString(cfg.ga.mutationMode) << "\n"
       << "# best training cost " << r.bestCost << " (fitness " << r.bestFitness
       << "), found in generation " << r.bestGeneration << "\n"
       << best.toYaml();
  AtomicOutputFile out(o.out);
  out.stream() << yaml.str();
  out.commit();
  if (logFile) logFile->commit();

  std::printf(
      "best cost %.6f fitness %.6f (generation %zu), %zu evaluations in %.1f s "
      "(%.1f/s, %u threads)\n",
      r.bestCost, r.bestFitness, r.bestGeneration, r.evaluations, elapsed,
      elapsed > 0 ? r.evaluations / elapsed : 0.0,
      cfg.ga.threads == 0 ? std::max(1U, std::thread::hardware_concurrency()) : cfg.ga.threads);
  for (std::size_t i = 0; i < r.bestGenes.size(); ++i)
    std::printf("  %s = %.6g\n", cfg.genes[i].name.c_str(), r.bestGenes[i]);
  std::printf("gains written to %s%s%s\n", o.out.c_str(), o.log.empty() ? "" : ", log to ",
              o.log.c_str());
  return 0;
}

WMRNAV_COMMAND(
    "tune", "Tune the fuzzy tracker's scaling factors with the binary GA",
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
      sub.add_option("--log", o->log, "per-generation CSV");
      sub.add_flag("--quiet,-q", o->quiet, "no progress output");
      return [o] { return run(*o); };
    });

}  // namespace
}  // namespace wmrnav::cli
