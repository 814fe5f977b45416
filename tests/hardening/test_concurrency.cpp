// Concurrency (issue 15 item 6): eight threads, one pipeline each (planner, smoother, tracker of
// their own), sharing one Scene and one CollisionWorld, give bit-identical results to a
// sequential run. tools/sanitize.sh --tsan runs this test under ThreadSanitizer.
#include <gtest/gtest.h>

#include <thread>

#include "TestData.h"
#include "wmrnav/pipeline/Pipeline.h"
#include "wmrnav/scene/SceneLoader.h"

namespace {

using namespace wmrnav;

struct Outcome {
  std::vector<Pose2> raw, smoothed, tracked;
  bool solved = false;
};

Outcome runOnce(const std::shared_ptr<const Scene>& scene,
                const std::shared_ptr<const CollisionWorld>& world) {
  PipelineOptions o;
  o.planningTime = 60.0;  // A* finishes far sooner; the limit only guards a hang
  o.sim.timeout = 120.0;
  const PipelineResult r = runPipeline(scene, o, world);
  Outcome out;
  out.solved = r.solved();
  out.raw = r.rawPath;
  if (r.smoothing) out.smoothed = r.smoothing->path;
  if (r.tracking)
    for (const auto& s : r.tracking->trace) out.tracked.push_back(s.pose);
  return out;
}

bool samePoses(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].yaw != b[i].yaw) return false;
  return true;
}

TEST(Concurrency, EightPipelinesOnSharedSceneAndWorldAreBitIdentical) {
  auto scene = std::make_shared<const Scene>(loadScene(test::projectMap("default.yaml").string()));
  auto world = std::make_shared<const CollisionWorld>(*scene);
  const Outcome ref = runOnce(scene, world);
  ASSERT_TRUE(ref.solved);
  ASSERT_FALSE(ref.smoothed.empty());
  ASSERT_FALSE(ref.tracked.empty());
  constexpr int kThreads = 8;
  std::vector<Outcome> got(kThreads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i)
    threads.emplace_back([&, i] { got[i] = runOnce(scene, world); });
  for (auto& t : threads) t.join();
  for (int i = 0; i < kThreads; ++i) {
    EXPECT_TRUE(got[i].solved) << i;
    EXPECT_TRUE(samePoses(got[i].raw, ref.raw)) << "raw path of thread " << i;
    EXPECT_TRUE(samePoses(got[i].smoothed, ref.smoothed)) << "smoothed path of thread " << i;
    EXPECT_TRUE(samePoses(got[i].tracked, ref.tracked)) << "tracking of thread " << i;
  }
}

}  // namespace
