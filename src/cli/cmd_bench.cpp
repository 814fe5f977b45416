// `wmrnav bench CONFIG [--out DIR] [--report DIR] [--shard i/N] [--runs N]`: OMPL benchmark sweep
// (docs/bench-format.md). Logs go to --out; --report also builds the SQLite database with
// ompl_benchmark_statistics and runs python/bench_report.py on it.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "Command.h"
#include "SceneOptions.h"
#include "wmrnav/bench/BenchmarkRunner.h"
#include "wmrnav/core/DataDir.h"
#include "wmrnav/core/Error.h"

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

// A report folder must be creatable and writable before a sweep of minutes or hours starts.
void checkReportFolder(const std::string& option, const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw wmrnav::InvalidArgument(option + " '" + dir + "' exists and is not a folder");
  fs::path probe = fs::path(dir);
  while (!probe.empty() && !fs::exists(probe, ec)) probe = probe.parent_path();
  if (probe.empty()) probe = ".";
  if (::access(probe.c_str(), W_OK) != 0)
    throw wmrnav::InvalidArgument(option + " '" + dir + "': '" + probe.string() +
                                  "' is not writable");
}

// An --out folder that already holds this config's logs would mix two sweeps: refuse unless
// --overwrite says so.
// (Shards of one sweep share a folder: only this shard's files count.)
void checkFreshOut(const std::string& out, std::string configName, const std::string& shardTag,
                   bool overwrite) {
  std::error_code ec;
  if (!fs::is_directory(out, ec)) return;
  for (char& c : configName)  // as BenchmarkRunner names its files
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  std::size_t n = 0;
  bool sidecar = false;  // written last: without it the sweep was interrupted
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string f = e.path().filename().string();
    const bool ours = f.rfind(configName + ".", 0) == 0 &&
                      (e.path().extension() == ".log" || e.path().extension() == ".json");
    const bool thisShard = shardTag.empty() ? f.find(".shard-") == std::string::npos
                                            : f.find(shardTag + ".") != std::string::npos;
    if (ours && thisShard) ++n;
    if (ours && thisShard && f == configName + shardTag + ".paths.json") sidecar = true;
  }
  if (n > 0 && !overwrite && !sidecar)
    throw wmrnav::InvalidArgument(
        "--out '" + out + "' holds an interrupted sweep of '" + configName + "' (" +
        std::to_string(n) +
        " complete experiment logs, no paths sidecar); its logs are kept: give a new folder, or "
        "--overwrite to run the sweep again from the start");
  if (n > 0 && !overwrite)
    throw wmrnav::InvalidArgument("--out '" + out + "' already holds " + std::to_string(n) +
                                  " result files of '" + configName +
                                  "'; give a new folder, or --overwrite to replace them");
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
    bool quiet = false, verbose = false, overwrite = false;
  };
  auto o = std::make_shared<Opts>();
  sub.add_option("config", o->config, "benchmark config (YAML)")->required();
  sub.add_option("--out", o->out, "folder for the OMPL logs and the paths sidecar")
      ->capture_default_str();
  sub.add_option("--report", o->report,
                 "build benchmark.db (ompl_benchmark_statistics) and the report in this folder");
  sub.add_option("--shard", o->shard, "run slice i/N (0 <= i < N) of scene x query x planner");
  sub.add_option("--runs", o->runs, "override the config's run count")
      ->check(wmrnav::cli::integerIn(1, 1000000));
  sub.add_flag("--overwrite", o->overwrite,
               "replace this config's results already in --out (default: refuse)");
  sub.add_flag("--quiet", o->quiet, "no progress output");
  sub.add_flag("-v,--verbose", o->verbose, "OMPL's informational messages");
  return [o]() -> int {
    ompl::msg::setLogLevel(o->verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
    // Shared maps for ${WMRNAV_DATA_DIR} in configs: the configure-time default unless set.
    ::setenv("WMRNAV_DATA_DIR", WMRNAV_DEFAULT_DATA_DIR, 0);
    const wmrnav::BenchmarkConfig cfg = wmrnav::loadBenchmarkConfig(o->config);
    checkReportFolder("--out", o->out);
    checkReportFolder("--report", o->report);
    if (cfg.hasSeed) ompl::RNG::setSeed(cfg.seed);
    wmrnav::BenchmarkRunOptions ro;
    ro.outDir = o->out;
    ro.runsOverride = o->runs;
    ro.progress = !o->quiet;
    if (!o->shard.empty()) {
      unsigned i = 0, n = 0;
      char slash = 0;
      std::istringstream in(o->shard);
      if (!(in >> i >> slash >> n) || slash != '/' || !in.eof() || n == 0 || i >= n)
        throw wmrnav::InvalidArgument("--shard: expected i/N with 0 <= i < N, got '" + o->shard +
                                      "'");
      ro.shardIndex = i;
      ro.shardCount = n;
    }
    checkFreshOut(o->out, cfg.name,
                  ro.shardCount > 1 ? ".shard-" + std::to_string(ro.shardIndex) + "-of-" +
                                          std::to_string(ro.shardCount)
                                    : "",
                  o->overwrite);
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
    checkReportFolder("--out", o->out);
    checkReportFolder("--report", o->report);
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
