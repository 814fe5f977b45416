// oc::RRT on the shipped scenes with FuzzySteeringSampler against OMPL's default directed
// control sampler (SimpleDirectedControlSampler: best of k random controls), same seeds, same
// process. Prints success rate and median / mean solve time per scene and sampler.
//
//   bench_control_sampler [runs=20] [time_limit_s=10]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <vector>

#include "BenchData.h"
#include "wmrnav/ompl/ControlSetup.h"
#include "wmrnav/scene/SceneLoader.h"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {
struct Stats {
  int solved = 0, runs = 0;
  std::vector<double> times;
};

// mode 0: OMPL default, 1: fuzzy only, 2: fuzzy + one random candidate (the default sampler)
Stats run(const std::shared_ptr<const wmrnav::Scene>& scene, int mode, int runs, double limit) {
  Stats st;
  for (int i = 0; i < runs; ++i) {
    auto ss = wmrnav::makeControlSetup(scene);
    const auto& si = ss->getSpaceInformation();
    if (mode > 0)
      si->setDirectedControlSamplerAllocator(
          wmrnav::FuzzySteeringSampler::allocator(scene->robot, wmrnav::Gains(), mode == 2));
    auto rrt = std::make_shared<oc::RRT>(si);
    rrt->setGoalBias(0.1);
    ss->setPlanner(rrt);
    const auto status = ss->solve(limit);
    ++st.runs;
    if (status == ob::PlannerStatus::EXACT_SOLUTION && ss->getSolutionPath().check()) {
      ++st.solved;
      st.times.push_back(ss->getLastPlanComputationTime());
    }
  }
  return st;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 20;
  const double limit = argc > 2 ? std::atof(argv[2]) : 10.0;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(1);
  std::printf("| scene | sampler | solved | median time [s] | speed-up vs default (median) |\n");
  std::printf("|---|---|---:|---:|---:|\n");
  for (const char* name : {"default.yaml", "office.yaml", "narrow_passage.yaml"}) {
    auto scene = std::make_shared<const wmrnav::Scene>(
        wmrnav::loadScene(wmrnav::bench::projectMap(name).string()));
    const Stats base = run(scene, 0, runs, limit);
    std::printf("| %s | OMPL default | %d/%d | %.3f | |\n", name, base.solved, base.runs,
                median(base.times));
    for (int mode : {1, 2}) {
      const Stats fz = run(scene, mode, runs, limit);
      std::printf("| %s | %s | %d/%d | %.3f | %.1fx |\n", name,
                  mode == 1 ? "FuzzySteeringSampler (fuzzy only)" : "FuzzySteeringSampler (default)",
                  fz.solved, fz.runs, median(fz.times), median(base.times) / median(fz.times));
    }
    std::fflush(stdout);
  }
  return 0;
}
