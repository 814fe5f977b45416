// Issue 15 item 5, faults: a validity checker that throws inside a planner (wmrnav::AStar and a
// stock OMPL planner, through makeSimpleSetup and through ompl::tools::Benchmark as `wmrnav
// bench` runs it), a map image that changes between load and use, a benchmark killed half-way,
// a full disk while a report is written (a real tiny tmpfs and a /dev/full node when root; the
// RLIMIT_FSIZE injection of test_findings.cpp otherwise). Under the sanitizer stage (ASan +
// LSan) these tests also prove that an exception through a planner leaks nothing.
#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#include <sanitizer/lsan_interface.h>
#define WMRNAV_LSAN 1
#endif
#endif

#include "../scene/PngWriter.h"
#include "CliRun.h"
#include "TestData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/ompl/AStar.h"
#include "wmrnav/ompl/PlannerRegistry.h"
#include "wmrnav/ompl/SimpleSetupFactory.h"
#include "wmrnav/scene/SceneLoader.h"

#ifdef WMRNAV_CLI_EXE
#define WMRNAV_CLI_EXE_OR_EMPTY WMRNAV_CLI_EXE
#else
#define WMRNAV_CLI_EXE_OR_EMPTY ""
#endif

namespace {

using namespace wmrnav;
using namespace wmrnav::test;
namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

// ---- a validity checker that throws inside a planner ------------------------------------------

constexpr const char* kFault = "collision service lost (injected fault)";

// Answers as the footprint checker does for its first `after` calls, then throws: a user's
// checker backed by a service that fails half-way through a query.
class ThrowingChecker : public ob::StateValidityChecker {
 public:
  ThrowingChecker(const ob::SpaceInformationPtr& si, ob::StateValidityCheckerPtr inner, int after)
      : ob::StateValidityChecker(si), inner_(std::move(inner)), left_(after) {}
  bool isValid(const ob::State* s) const override {
    if (left_.fetch_sub(1) <= 0) throw std::runtime_error(kFault);
    return inner_->isValid(s);
  }
  void rearm(int after) { left_ = after; }
  int calls(int after) const { return after - left_.load(); }

 private:
  ob::StateValidityCheckerPtr inner_;
  mutable std::atomic<int> left_;
};

struct Setup {
  std::shared_ptr<og::SimpleSetup> ss;
  std::shared_ptr<ThrowingChecker> checker;
};

// wmrnav::AStar directly (the sanitizer build has no planner plugins), stock planners by name.
ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "wmrnav::AStar") return std::make_shared<AStar>(si);
  return PlannerRegistry::instance().create(name, si);
}

Setup throwingSetup(const std::string& planner, int after) {
  auto scene = std::make_shared<const Scene>(loadScene(projectMap("default.yaml").string()));
  Setup s;
  s.ss = makeSimpleSetup(scene);
  const auto si = s.ss->getSpaceInformation();
  s.checker = std::make_shared<ThrowingChecker>(si, s.ss->getStateValidityChecker(), after);
  s.ss->setStateValidityChecker(s.checker);
  // A stock planner's motions checked through the checker too (as a user's plain checker would
  // be): with wmrnav's swept-footprint motion validator it may finish before the checker's
  // `after` calls run out, depending on its random samples. Not for A*, whose throwing solve()
  // stays leak-checked: OMPL's DiscreteMotionValidator leaks its scratch state on a throw.
  if (planner != "wmrnav::AStar")
    si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
  s.ss->setPlanner(makePlanner(planner, si));
  return s;
}

// OMPL's messages, collected (Benchmark reports a throwing planner through OMPL_ERROR).
class Collect : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    std::lock_guard<std::mutex> lock(m);
    if (level >= ompl::msg::LOG_ERROR) errors.push_back(text);
  }
  std::mutex m;
  std::vector<std::string> errors;
};

// Collects OMPL's errors for the lifetime of the object.
struct CollectErrors {
  Collect collect;
  ompl::msg::OutputHandler* previous = ompl::msg::getOutputHandler();
  CollectErrors() { ompl::msg::useOutputHandler(&collect); }
  ~CollectErrors() { ompl::msg::useOutputHandler(previous); }
  std::size_t count(const std::string& fragment) {
    std::lock_guard<std::mutex> lock(collect.m);
    std::size_t n = 0;
    for (const auto& e : collect.errors) n += e.find(fragment) != std::string::npos;
    return n;
  }
};

// The fault surfaces as a clear error: either the checker's own exception reaches the caller of
// solve() (OMPL's stock planners), or the planner returns CRASH and reports the checker's
// message through OMPL's error log (wmrnav::AStar catches what its search throws). Then the
// planner stays usable: after clear() the same object solves the query once the checker works.
void expectFaultSurfacesAndPlannerRecovers(const std::string& planner, int after,
                                           bool expectThrow) {
  auto s = throwingSetup(planner, after);
  {
    CollectErrors errors;
#ifdef WMRNAV_LSAN
    // OMPL 1.5.2's stock planners leak their scratch motion and state when the checker throws
    // out of solve() (RRTConnect::solve frees them only at its end). Third-party, and OMPL has no
    // frame pointers, so no suppression pattern can name the caller: this one throwing solve()
    // of a stock planner is not leak-checked. wmrnav::AStar's is.
    std::unique_ptr<__lsan::ScopedDisabler> ompl;
    if (expectThrow) ompl = std::make_unique<__lsan::ScopedDisabler>();
#endif
    try {
      const auto status = s.ss->solve(30.0);
      EXPECT_FALSE(expectThrow) << planner << ": returned " << status.asString();
      EXPECT_EQ(status, ob::PlannerStatus::CRASH) << planner << ": " << status.asString();
      EXPECT_EQ(errors.count(kFault), 1U) << planner << ": the checker's message is reported";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(expectThrow) << planner << ": threw " << e.what();
      EXPECT_STREQ(e.what(), kFault) << planner;
    }
  }
  s.checker->rearm(INT_MAX);
  s.ss->clear();
  const auto status = s.ss->solve(30.0);
  EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << planner << ": " << status.asString();
  EXPECT_TRUE(s.ss->haveExactSolutionPath()) << planner;
}

TEST(Faults, ValidityCheckerThrowsInsideAStar) {
  // After 0 calls: the start check throws; after 200: inside the search.
  for (int after : {0, 200})
    expectFaultSurfacesAndPlannerRecovers("wmrnav::AStar", after, /*expectThrow=*/false);
}

TEST(Faults, ValidityCheckerThrowsInsideRRTConnect) {
  for (int after : {0, 50})
    expectFaultSurfacesAndPlannerRecovers("geometric::RRTConnect", after, /*expectThrow=*/true);
}

TEST(Faults, ValidityCheckerThrowsInsideABenchmark) {
  // As `wmrnav bench` runs planners (BenchmarkRunner: makeSimpleSetup + ompl::tools::Benchmark).
  // A fault present from the start stops the sweep before any run with the checker's exception
  // (OMPL samples the checker for the experiment's setup info; `wmrnav bench` prints it as its
  // one-line error, keeping the logs of experiments already completed).
  const ot::Benchmark::Request req(5.0, 2048.0, 2, 0.1, /*displayProgress=*/false,
                                   /*saveConsoleOutput=*/false, /*simplify=*/false);
  {
    auto s = throwingSetup("wmrnav::AStar", 0);
    ot::Benchmark bench(*s.ss, "faults");
    bench.addPlanner(s.ss->getPlanner());
#ifdef WMRNAV_LSAN
    // OMPL's SpaceInformation::probabilityOfValidState leaks its sample state on the throw.
    __lsan::ScopedDisabler ompl;
#endif
    try {
      bench.benchmark(req);
      ADD_FAILURE() << "the benchmark ran with a checker that always throws";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), kFault);
    }
  }
  // A fault during the runs: every run of both planners meets it; the sweep completes, each run
  // is recorded unsolved, the error is reported once per run, nothing crashes or leaks.
  auto s = throwingSetup("wmrnav::AStar", INT_MAX);
  const auto si = s.ss->getSpaceInformation();
  ot::Benchmark bench(*s.ss, "faults");
  bench.addPlanner(s.ss->getPlanner());
#ifndef WMRNAV_LSAN
  // Not under LSan: OMPL's RRTConnect leaks its scratch state when the checker throws, in the
  // harness's planner thread, where no scope can exempt it (see above); A* stays leak-checked.
  bench.addPlanner(makePlanner("geometric::RRTConnect", si));
  constexpr std::size_t kPlanners = 2;
#else
  constexpr std::size_t kPlanners = 1;
#endif
  bench.setPreRunEvent([&](const ob::PlannerPtr&) { s.checker->rearm(0); });
  bench.setPostRunEvent(
      [&](const ob::PlannerPtr&, ot::Benchmark::RunProperties&) { s.checker->rearm(INT_MAX); });
  testing::internal::CaptureStderr();
  bench.benchmark(req);
  const std::string err = testing::internal::GetCapturedStderr();
  const auto& exp = bench.getRecordedExperimentData();
  ASSERT_EQ(exp.planners.size(), kPlanners);
  for (const auto& p : exp.planners) {
    ASSERT_EQ(p.runs.size(), 2U) << p.name;
    const bool astar = p.name.find("AStar") != std::string::npos;
    for (const auto& run : p.runs) {
      ASSERT_TRUE(run.count("solved BOOLEAN") && run.count("status ENUM")) << p.name;
      EXPECT_EQ(run.at("solved BOOLEAN"), "0") << p.name;
      // A* returns CRASH (7); OMPL's harness records UNKNOWN (0) for a planner that threw.
      EXPECT_EQ(run.at("status ENUM"),
                std::to_string(astar ? ob::PlannerStatus::CRASH : ob::PlannerStatus::UNKNOWN))
          << p.name;
    }
  }
  // OMPL's harness prints a thrown planner's message on stderr, once per run.
  std::size_t thrown = 0;
  for (auto at = err.find(std::string("*** ") + kFault); at != std::string::npos;
       at = err.find(std::string("*** ") + kFault, at + 1))
    ++thrown;
  EXPECT_EQ(thrown, 2 * (kPlanners - 1)) << err;
  std::ostringstream log;
  EXPECT_TRUE(bench.saveResultsToStream(log));
  EXPECT_NE(log.str().find("2 runs"), std::string::npos);
}

// ---- a map image that changes between load and use --------------------------------------------

TEST(Faults, MapImageTruncatedOrReplacedBetweenLoadAndUse) {
  const auto png =
      writeText("swap.png", encodePng(8, 8, 8, 0, std::vector<std::uint16_t>(64, 255)));
  const auto yaml = writeText("swap.yaml",
                              "image: swap.png\nresolution: 0.5\norigin: [0, 0, 0]\n"
                              "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 0\n");
  const Scene s = loadScene(yaml.string());
  // Truncated to nothing, then replaced by a folder: the loaded scene is unaffected (it holds its
  // grid), a reload names the image and says what is wrong with it.
  writeText("swap.png", "");
  const CollisionWorld w(s);
  EXPECT_FALSE(w.inCollision(Pose2(2, 2, 0)));
  try {
    (void)loadScene(yaml.string());
    ADD_FAILURE() << "an empty image was accepted";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("swap.png"), std::string::npos) << e.what();
  }
  fs::remove(png);
  fs::create_directory(png);
  try {
    (void)loadScene(yaml.string());
    ADD_FAILURE() << "a folder was accepted as the image";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("swap.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  fs::remove(png);
}

// ---- disk full ----------------------------------------------------------------------------

// A character device like /dev/full (1, 7) in the scratch folder: writing to it fails with ENOSPC.
// Needs root (mknod); the test skips otherwise. A regression that renamed a temporary onto a
// device would replace this node, not the machine's /dev/full.
fs::path fullDevice() {
  const fs::path p = scratch() / "full";
  if (!fs::exists(p) && ::mknod(p.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0) return {};
  return p;
}

TEST(Faults, DiskFullOnADeviceIsAnErrorAndTheDeviceStays) {
  const fs::path dev = fullDevice();
  if (dev.empty()) GTEST_SKIP() << "mknod needs root";
  try {
    AtomicOutputFile f(dev.string());
    for (int i = 0; i < 10000; ++i) f.stream() << "0123456789";
    f.commit();
    ADD_FAILURE() << "a write to a full device succeeded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_character_file(dev)) << "the device node was replaced";
  for (const auto& e : fs::directory_iterator(scratch()))
    EXPECT_EQ(e.path().filename().string().find("full.tmp"), std::string::npos) << e.path();
}

TEST(Faults, DiskFullOnADeviceThroughPlanJson) {
  WMRNAV_REQUIRE_CLI();
  const fs::path dev = fullDevice();
  if (dev.empty()) GTEST_SKIP() << "mknod needs root";
  const auto r = runCli({"plan", projectFile("maps/default.yaml"), "--json", dev.string()});
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find("error writing " + dev.string() + ": No space left on device"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_character_file(dev)) << "the device node was replaced";
}

// A 64 KiB tmpfs in a private mount namespace (a child process: the mount vanishes with it),
// filled but one page: the report does not fit. Returns the child's verdict lines, or "SKIP".
std::string onFullTmpfs(const std::function<std::string(const fs::path&)>& body) {
  const fs::path dir = scratch() / "tiny";
  const fs::path verdict = scratch() / "verdict.txt";
  fs::create_directories(dir);
  const pid_t pid = ::fork();
  if (pid < 0) return "SKIP fork failed";
  if (pid == 0) {
    std::string v;
    if (::unshare(CLONE_NEWNS) != 0 ||
        ::mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
        ::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
      v = "SKIP needs root (mount namespace and tmpfs)";
    } else {
      {
        std::ofstream ballast(dir / "ballast", std::ios::binary);
        const std::string block(4096, 'x');
        while (ballast.write(block.data(), block.size())) ballast.flush();
      }
      fs::resize_file(dir / "ballast", fs::file_size(dir / "ballast") - 4096);
      v = body(dir);
      for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename() != "ballast") v += "\nFILE " + e.path().filename().string();
    }
    std::ofstream(verdict) << v;
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status)) return "child died";
  return readText(verdict);
}

TEST(Faults, DiskFullOnATinyTmpfsLeavesNoFile) {
  const std::string v = onFullTmpfs([](const fs::path& dir) -> std::string {
    try {
      AtomicOutputFile f((dir / "report.json").string());
      for (int i = 0; i < 10000; ++i) f.stream() << "0123456789";
      f.commit();
      return "COMMITTED";
    } catch (const Error& e) {
      return std::string("ERROR ") + e.what();
    }
  });
  if (v.rfind("SKIP", 0) == 0) GTEST_SKIP() << v;
  EXPECT_NE(v.find("ERROR error writing"), std::string::npos) << v;
  EXPECT_NE(v.find("No space left on device"), std::string::npos) << v;
  EXPECT_EQ(v.find("FILE "), std::string::npos) << "a file was left: " << v;
}

TEST(Faults, DiskFullOnATinyTmpfsThroughPlanJson) {
  WMRNAV_REQUIRE_CLI();
  const std::string v = onFullTmpfs([](const fs::path& dir) -> std::string {
    const auto r = runCli(
        {"plan", projectFile("maps/default.yaml"), "--json", (dir / "report.json").string()});
    return "CODE " + std::to_string(r.code) + "\nLINES " + std::to_string(r.errLines()) + "\nERR " +
           r.err;
  });
  if (v.rfind("SKIP", 0) == 0) GTEST_SKIP() << v;
  EXPECT_NE(v.find("CODE 2\n"), std::string::npos) << v;
  EXPECT_NE(v.find("LINES 1\n"), std::string::npos) << v;
  EXPECT_NE(v.find("No space left on device"), std::string::npos) << v;
  EXPECT_EQ(v.find("FILE "), std::string::npos) << "a file was left: " << v;
}

// ---- a benchmark killed half-way ------------------------------------------------------------

bool completeOmplLog(const std::string& text) {
  return text.rfind("OMPL version 1.", 0) == 0 && text.size() > 2 &&
         text.compare(text.size() - 2, 2, ".\n") == 0;
}

TEST(Faults, BenchmarkKilledHalfWayKeepsCompletedLogs) {
  WMRNAV_REQUIRE_CLI();
  // Six experiments (time limits) of RRT*, which plans until its limit: ~1 s each.
  const auto cfg =
      writeText("killed.yaml",
                "name: killed\ntime_limit: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]\nruns: 1\nseed: 3\n"
                "planner_configs:\n  RRTstar: {type: geometric::RRTstar}\n"
                "scenes:\n  - file: " +
                    projectFile("maps/default.yaml") + "\n");
  const fs::path out = scratch() / "killed-out";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::freopen("/dev/null", "w", stderr);
    ::freopen("/dev/null", "w", stdout);
    ::execl(WMRNAV_CLI_EXE_OR_EMPTY, "wmrnav", "bench", cfg.c_str(), "--out", out.c_str(),
            "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  auto logs = [&] {
    std::vector<fs::path> v;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out, ec))
      if (e.path().extension() == ".log") v.push_back(e.path());
    return v;
  };
  const auto t0 = std::chrono::steady_clock::now();
  while (logs().size() < 2 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGTERM);  // as a cluster scheduler or Ctrl-C ends a sweep
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed";
  const auto kept = logs();
  ASSERT_GE(kept.size(), 2U);
  ASSERT_LT(kept.size(), 6U);
  std::map<fs::path, std::string> before;
  for (const auto& l : kept) {
    before[l] = readText(l);
    EXPECT_TRUE(completeOmplLog(before[l])) << l << " is not a complete OMPL log";
  }
  EXPECT_FALSE(fs::exists(out / "killed.paths.json"));
  // Running the same sweep into the folder is refused, naming the interruption; the logs stay.
  const auto again = runCli({"bench", cfg.string(), "--out", out.string(), "--quiet"});
  EXPECT_EQ(again.code, 2) << again.err;
  EXPECT_EQ(again.errLines(), 1) << again.err;
  EXPECT_NE(again.err.find("holds an interrupted sweep of 'killed'"), std::string::npos)
      << again.err;
  for (const auto& [l, text] : before) EXPECT_EQ(readText(l), text) << l;
  // --overwrite runs it again from the start and completes it.
  const auto redo =
      runCli({"bench", cfg.string(), "--out", out.string(), "--quiet", "--overwrite"}, 120);
  EXPECT_EQ(redo.code, 0) << redo.err;
  EXPECT_EQ(logs().size(), 6U);
  for (const auto& l : logs()) EXPECT_TRUE(completeOmplLog(readText(l))) << l;
  EXPECT_TRUE(fs::exists(out / "killed.paths.json"));
}

}  // namespace
