// GA run time of the whole-controller experiment (issue 13, acceptance: G = 100, N = 30 on the
// full training set <= 120 s). A plain timed binary, not Google Benchmark: one run takes tens of
// seconds, so it runs once per G, no repetitions.
//
// The training paths are the experiment's: python/ga_experiment.py samples its queries with
// Python's RNG and plans each with `wmrnav plan`, caching them in PATHS (out/ga/paths.yaml, written
// by `ga_experiment.py --paths-only`). The benchmark reads that file and appends it to
// config/tuning/experiment.yaml exactly as the script's write_config does, so the GA sees the
// same 21 training paths, cost and GA settings as `wmrnav tune` in the experiment.
//
//   bench_ga_run [PATHS.yaml] [--controller fuzzy_ff] [--seed 3] [--generations 100]
//                [--baseline 20] [--threads 0]
//
// Reports, per run, wall and process CPU time (all threads), distinct evaluations and evaluations
// per second; the baseline is the G = 20 run in the same process, so G100/G20 shows the cost
// scales with the number of evaluations.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "wmrnav/tuning/ControllerTuner.h"
#include "wmrnav/tuning/GaConfig.h"
#include "wmrnav/tuning/TuningConfig.h"

namespace {

using namespace wmrnav;

double processCpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct RunTimes {
  std::size_t generations = 0, evaluations = 0;
  double wall = 0, cpu = 0, bestCost = 0;
};

RunTimes timedRun(TuningConfig cfg, std::size_t generations) {
  cfg.ga.generations = generations;
  cfg.ga.validate();
  const ControllerTuner tuner(cfg);
  const double c0 = processCpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  const GaResult r = tuner.run();
  RunTimes t;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t.cpu = processCpuSeconds() - c0;
  t.generations = generations;
  t.evaluations = r.evaluations;
  t.bestCost = r.bestCost;
  return t;
}

void print(const char* label, const RunTimes& t) {
  std::printf(
      "%-9s G=%-3zu evaluations %5zu  wall %7.1f s  CPU %7.1f s  %6.1f eval/s wall  "
      "%6.1f ms CPU/eval  best cost %.6f\n",
      label, t.generations, t.evaluations, t.wall, t.cpu,
      t.wall > 0 ? static_cast<double>(t.evaluations) / t.wall : 0.0,
      t.evaluations ? 1e3 * t.cpu / static_cast<double>(t.evaluations) : 0.0, t.bestCost);
}

int run(int argc, char** argv) {
  const std::filesystem::path src(WMRNAV_SOURCE_DIR);
  std::string paths = (src / "out/ga/paths.yaml").string();
  std::string controller = "fuzzy_ff";
  std::uint64_t seed = 3;  // the slowest fuzzy_ff ideal run of docs/RESULTS.md
  std::size_t generations = 100, baseline = 20;
  long threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_ga_run: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--controller")
      controller = next();
    else if (a == "--seed")
      seed = std::stoull(next());
    else if (a == "--generations")
      generations = std::stoul(next());
    else if (a == "--baseline")
      baseline = std::stoul(next());
    else if (a == "--threads")
      threads = std::stol(next());
    else if (!a.empty() && a[0] != '-')
      paths = a;
    else {
      std::fprintf(stderr, "bench_ga_run: unknown option '%s'\n", a.c_str());
      return 2;
    }
  }
  if (!std::filesystem::exists(paths)) {
    std::printf(
        "SKIP: no experiment paths at %s. Make them with\n"
        "  /usr/bin/python3 python/ga_experiment.py --paths-only --work out/ga\n"
        "and pass the paths.yaml as the first argument.\n",
        paths.c_str());
    return 0;
  }
  // As ga_experiment.py's write_config: experiment.yaml plus the cached cases (top-level keys
  // training / validation / held_out), relative names resolved against experiment.yaml.
  const std::string base = (src / "config/tuning/experiment.yaml").string();
  // experiment.yaml holds empty placeholders for the case lists: drop them, as the script does.
  std::istringstream baseText(readFile(base));
  std::string merged, line;
  while (std::getline(baseText, line))
    if (line.rfind("training:", 0) != 0 && line.rfind("validation:", 0) != 0 &&
        line.rfind("held_out:", 0) != 0)
      merged += line + "\n";
  TuningConfig cfg = TuningConfig::fromYamlString(merged + readFile(paths), base);
  cfg.selectController(controller);
  cfg.ga.seed = seed;
  cfg.ga.threads = static_cast<unsigned>(threads);
  const unsigned nThreads =
      cfg.ga.threads == 0 ? std::max(1U, std::thread::hardware_concurrency()) : cfg.ga.threads;
  double load[3] = {0, 0, 0};
  std::ifstream("/proc/loadavg") >> load[0] >> load[1] >> load[2];
  std::printf(
      "GA run time: controller %s, disturbances %s, %zu training paths (%s), N = %zu, "
      "seed %llu, %u threads, cache %s\nload average before: %.2f %.2f %.2f\n",
      controller.c_str(), cfg.disturbances.c_str(), cfg.training.size(), paths.c_str(),
      cfg.ga.population, static_cast<unsigned long long>(seed), nThreads, toString(cfg.ga.cache),
      load[0], load[1], load[2]);
  std::fflush(stdout);
  const RunTimes b = timedRun(cfg, baseline);
  print("baseline", b);
  std::fflush(stdout);
  const RunTimes t = timedRun(cfg, generations);
  print("target", t);
  std::ifstream("/proc/loadavg") >> load[0] >> load[1] >> load[2];
  std::printf("load average after: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  std::printf("ratio G%zu/G%zu: wall %.2f  CPU %.2f  evaluations %.2f\n", generations, baseline,
              b.wall > 0 ? t.wall / b.wall : 0.0, b.cpu > 0 ? t.cpu / b.cpu : 0.0,
              b.evaluations ? static_cast<double>(t.evaluations) / b.evaluations : 0.0);
  std::printf("target <= 120 s wall: %s (%.1f s)\n", t.wall <= 120.0 ? "met" : "MISSED", t.wall);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_ga_run: %s\n", e.what());
    return 1;
  }
}
