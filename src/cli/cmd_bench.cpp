// `wmrnav bench CONFIG [--out DIR] [--report DIR] [--shard i/N] [--runs N]`: OMPL benchmark sweep
// (docs/bench-format.md). Logs go to --out; --report also builds the SQLite database with
// ompl_benchmark_statistics and runs python/bench_report.py on it.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "Command.h"
#include "wmrnav/core/DataDir.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/ompl/BenchmarkRunner.h"

namespace fs = std::filesystem;

namespace {

std::string quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string envOr(const char* var, const std::string& dflt) {
  const char* v = std::getenv(var);
  return v && *v ? v : dflt;
}

// share/wmrnav/python next to the running library (installed or build tree, core/DataDir.h).
std::string reportScript(const std::string& name) {
  if (const char* v = std::getenv("WMRNAV_REPORT_SCRIPT"); v && *v)
    return (fs::path(v).parent_path() / name).string();
  return wmrnav::shareDir() + "/python/" + name;
}

int runShell(const std::string& cmd, bool echo) {
  if (echo) std::cerr << "+ " << cmd << "\n";
  const int rc = std::system(cmd.c_str());
  return rc == 0 ? 0 : 1;
}

}  // namespace

static auto setupBench = [](CLI::App& sub) -> std::function<int()> {
  struct Opts {
    std::string config, out = "bench-out", report, shard;
    unsigned runs = 0;
    bool quiet = false, verbose = false;
  };
  auto o = std::make_shared<Opts>();
  sub.add_option("config", o->config, "benchmark config (YAML)")->required();
  sub.add_option("--out", o->out, "folder for the OMPL logs and the paths sidecar")
      ->capture_default_str();
  sub.add_option("--report", o->report,
                 "build benchmark.db (ompl_benchmark_statistics) and the report in this folder");
  sub.add_option("--shard", o->shard, "run slice i/N (0 <= i < N) of scene x query x planner");
  sub.add_option("--runs", o->runs, "override the config's run count");
  sub.add_flag("--quiet", o->quiet, "no progress output");
  sub.add_flag("-v,--verbose", o->verbose, "OMPL's informational messages");
  return [o]() -> int {
    ompl::msg::setLogLevel(o->verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
    // Shared maps for ${WMRNAV_DATA_DIR} in configs: the configure-time default unless set.
    ::setenv("WMRNAV_DATA_DIR", WMRNAV_DEFAULT_DATA_DIR, 0);
    const wmrnav::BenchmarkConfig cfg = wmrnav::loadBenchmarkConfig(o->config);
    if (cfg.hasSeed) ompl::RNG::setSeed(cfg.seed);
    wmrnav::BenchmarkRunOptions ro;
    ro.outDir = o->out;
    ro.runsOverride = o->runs;
    ro.progress = !o->quiet;
    if (!o->shard.empty()) {
      unsigned i = 0, n = 0;
      char slash = 0;
      std::istringstream in(o->shard);
      if (!(in >> i >> slash >> n) || slash != '/' || !in.eof())
        throw wmrnav::InvalidArgument("--shard: expected i/N, got '" + o->shard + "'");
      ro.shardIndex = i;
      ro.shardCount = n;
    }
    const auto res = wmrnav::runBenchmark(cfg, ro);
    std::cout << "bench: " << res.runs << " runs of " << res.tasks << " planner configs in "
              << res.logFiles.size() << " experiments\n";
    for (const auto& l : res.logFiles) std::cout << "  log   " << l << "\n";
    std::cout << "  paths " << res.pathsFile << "\n";
    if (o->report.empty()) return 0;

    fs::create_directories(o->report);
    const std::string db = (fs::path(o->report) / "benchmark.db").string();
    const std::string py = envOr("WMRNAV_PYTHON", "/usr/bin/python3");
    const std::string stats =
        envOr("WMRNAV_OMPL_BENCHMARK_STATISTICS", "/usr/bin/ompl_benchmark_statistics");
    std::string cmd = quote(py) + " " + quote(stats) + " -d " + quote(db);
    for (const auto& l : res.logFiles) cmd += " " + quote(l);
    cmd += " >/dev/null";
    if (runShell(cmd, !o->quiet) != 0)
      throw wmrnav::Error("bench: ompl_benchmark_statistics failed");
    if (runShell(quote(py) + " " + quote(reportScript("bench_report.py")) + " " + quote(db) + " " +
                     quote(o->report) + " --paths " + quote(res.pathsFile),
                 !o->quiet) != 0)
      throw wmrnav::Error("bench: report script failed");
    std::cout << "  report " << (fs::path(o->report) / "index.md").string() << "\n";
    return 0;
  };
};

WMRNAV_COMMAND("bench", "OMPL benchmark sweep (ompl::tools::Benchmark logs, report)", setupBench);

// `wmrnav bench-track CONFIG [--out DIR] [--report DIR]`: every controller on the same smoothed
// paths (the config's tracking: section), CSV + JSON traces, plots by python/track_report.py.
static auto setupBenchTrack = [](CLI::App& sub) -> std::function<int()> {
  struct Opts {
    std::string config, out = "bench-out", report;
    bool quiet = false;
  };
  auto o = std::make_shared<Opts>();
  sub.add_option("config", o->config, "benchmark config with a tracking: section")->required();
  sub.add_option("--out", o->out, "folder for the CSV and the traces")->capture_default_str();
  sub.add_option("--report", o->report, "write plots and a Markdown summary here");
  sub.add_flag("--quiet", o->quiet, "no progress output");
  return [o]() -> int {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ::setenv("WMRNAV_DATA_DIR", WMRNAV_DEFAULT_DATA_DIR, 0);
    const wmrnav::BenchmarkConfig cfg = wmrnav::loadBenchmarkConfig(o->config);
    if (cfg.hasSeed) ompl::RNG::setSeed(cfg.seed);
    const auto res = wmrnav::runTrackingBenchmark(cfg, o->out, !o->quiet);
    std::cout << "bench-track: " << res.runs << " runs on " << (res.queries - res.failedPlans)
              << " of " << res.queries << " paths\n  csv    " << res.csvFile << "\n  traces "
              << res.tracesFile << "\n";
    if (o->report.empty()) return 0;
    const std::string py = envOr("WMRNAV_PYTHON", "/usr/bin/python3");
    const std::string script = reportScript("track_report.py");
    if (runShell(quote(py) + " " + quote(script) + " " + quote(res.csvFile) + " " +
                     quote(res.tracesFile) + " " + quote(o->report),
                 !o->quiet) != 0)
      throw wmrnav::Error("bench-track: report script failed");
    return 0;
  };
};

WMRNAV_COMMAND("bench-track",
               "path-tracking benchmark: every controller on the same smoothed paths",
               setupBenchTrack);
