#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "TestData.h"
#include "wmrnav/collision/CollisionWorld.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/tuning/FuzzyTuner.h"

using namespace wmrnav;

namespace {
std::string configDir() { return (test::sourceDir() / "config" / "tuning").string(); }

// One short training path on the shipped default scene; small GA.
std::string smallConfig() {
  return R"(
genes:
  - {name: K_v,     bits: 6, min: 0.2, max: 1.0}
  - {name: K_omega, bits: 6, min: 0.5, max: 4.0}
ga: {population: 6, generations: 3, elitism: 1, seed: 4, cache: run}
training:
  - name: east
    scene: ../../maps/default.yaml
    waypoints: [[15.2, 5.5], [15.2, 7.5], [15.2, 10.0], [16.0, 11.2], [19.0, 11.2]]
)";
}
}  // namespace

TEST(BsplineReferencePath, EndsTangentsAndSpacing) {
  const ReferencePath p =
      bsplineReferencePath({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 1}, {5, 2}}, 4, 0.05);
  EXPECT_NEAR(p.front().x, 0.0, 1e-12);
  EXPECT_NEAR(p.back().x, 5.0, 1e-9);
  EXPECT_NEAR(p.back().y, 2.0, 1e-9);
  // The first control-point run is collinear, so the start is straight along +x.
  EXPECT_NEAR(p.front().yaw, 0.0, 1e-9);
  EXPECT_NEAR(p.back().yaw, std::atan2(1.0, 1.0), 1e-6);
  for (std::size_t i = 1; i < p.size(); ++i)
    EXPECT_LE(p.arcLength(i) - p.arcLength(i - 1), 0.05 + 1e-9);
  EXPECT_THROW(bsplineReferencePath({{0, 0}, {1, 0}}, 4), InvalidArgument);
  EXPECT_THROW(bsplineReferencePath({{0, 0}, {1, 0}, {2, 0}, {3, 0}}, 4, 0.0), InvalidArgument);
}

TEST(TrackingCase, RejectsAReferenceThroughAnObstacle) {
  auto scene = std::make_shared<const Scene>(loadScene(test::projectMap("default.yaml").string()));
  // Straight through wall W1 (x 5.5..6.5, y < 10).
  EXPECT_THROW(makeTrackingCase("bad", scene,
                                bsplineReferencePath({{4, 3}, {5, 3}, {7, 3}, {8, 3}})),
               GeometryError);
  const TrackingCase ok = makeTrackingCase(
      "ok", scene, bsplineReferencePath({{15.2, 5.5}, {15.2, 7.5}, {15.2, 10}, {16, 11.2}}));
  EXPECT_TRUE(ok.world);
  EXPECT_EQ(ok.robot.halfAxle, scene->robot.halfAxle);
}

TEST(TrackingCost, CaseCostFormula) {
  TrackingCase c;
  c.name = "line";
  c.path = std::make_shared<const ReferencePath>(
      ReferencePath::fromPoints({{0, 0}, {10, 0}}));
  TrackingCostWeights w;
  TrackingSimSettings sim;
  const TrackingCost tc({c}, w, sim);
  const double tRef = 10.0 / sim.referenceSpeed;
  TrackingMetrics m;
  m.success = true;
  m.timeToGoal = 24.0;
  m.rmsWheelSpeedError = 2.0;
  m.rmsCrossTrack = 0.03;
  EXPECT_NEAR(tc.caseCost(m, tRef, 10.0), 0.5 * 2.0 + 20.0 * 0.03 + (24.0 / 20.0 - 1), 1e-12);
  TrackingMetrics early = m;
  early.timeToGoal = 15.0;  // faster than T_ref: no time term, only lateness counts
  EXPECT_NEAR(tc.caseCost(early, tRef, 10.0), 0.5 * 2.0 + 20.0 * 0.03, 1e-12);
  TrackingMetrics f = m;
  f.success = false;
  f.collided = true;
  f.finalPositionError = 4.0;
  const double timeout = sim.timeoutFactor * tRef + sim.timeoutSlack;
  EXPECT_NEAR(tc.caseCost(f, tRef, 10.0),
              0.5 * 2.0 + 20.0 * 0.03 + timeout / tRef - 1 + w.collision + w.remaining * 0.4,
              1e-12);
  f.collided = false;
  f.timedOut = true;
  EXPECT_NEAR(tc.caseCost(f, tRef, 10.0),
              0.5 * 2.0 + 20.0 * 0.03 + timeout / tRef - 1 + w.timeout + w.remaining * 0.4,
              1e-12);
  EXPECT_DOUBLE_EQ(tc.simOptions(c).timeout, timeout);
  EXPECT_DOUBLE_EQ(tc.simOptions(c).nominalSpeed, sim.referenceSpeed);
  TrackingCostWeights wm;
  wm.maxCrossTrack = 5.0;
  TrackingMetrics mm = m;
  mm.maxCrossTrack = 0.08;
  EXPECT_NEAR(TrackingCost({c}, wm, sim).caseCost(mm, tRef, 10.0) - tc.caseCost(mm, tRef, 10.0),
              5.0 * 0.08, 1e-12);
  TrackingCostWeights bad;
  bad.time = -1;
  EXPECT_THROW(TrackingCost({c}, bad), InvalidArgument);
  EXPECT_THROW(TrackingCost({}, w), InvalidArgument);
}

TEST(TuningConfig, DefaultConfigLoadsWithValidPaths) {
  const TuningConfig cfg = TuningConfig::fromYamlFile(configDir() + "/default.yaml");
  EXPECT_EQ(cfg.genes.size(), 5U);
  EXPECT_EQ(cfg.ga.population, 30U);
  EXPECT_EQ(cfg.ga.generations, 100U);
  EXPECT_GE(cfg.training.size(), 2U);
  EXPECT_GE(cfg.heldOut.size(), 1U);
  // Held-out scenes are not training scenes.
  for (const auto& h : cfg.heldOut)
    for (const auto& t : cfg.training) EXPECT_NE(h.scene, t.scene) << h.name;
  EXPECT_EQ(loadTrackingCases(cfg.training).size(), cfg.training.size());
  EXPECT_EQ(loadTrackingCases(cfg.heldOut).size(), cfg.heldOut.size());
}

// The GA generalised badly when no training gap was as tight as the held-out 0.42 m slot
// (docs/RESULTS.md): keep a training path whose lateral room is at most the tightest held-out
// one, and keep the peak cross-track term weighted so swings cost before they collide.
// Lateral room at a pose: how far the footprint can slide sideways (both ways, capped at kCap)
// before touching an obstacle; the walk steps by the clearance, so it cannot step over a wall.
TEST(TuningConfig, DefaultTrainingIsAsTightAsHeldOut) {
  const TuningConfig cfg = TuningConfig::fromYamlFile(configDir() + "/default.yaml");
  EXPECT_GT(cfg.cost.maxCrossTrack, 0.0);
  constexpr double kCap = 0.5;
  auto slide = [&](const CollisionWorld& w, Pose2 p, double dir) {
    const double nx = -std::sin(p.yaw) * dir, ny = std::cos(p.yaw) * dir;
    double off = 0.0;
    while (off < kCap) {
      const Pose2 q{p.x + off * nx, p.y + off * ny, p.yaw};
      const double c = w.clearance(q, kCap);
      if (c < 1e-3) break;
      off += c;
    }
    return std::min(off, kCap);
  };
  auto minRoom = [&](const std::vector<TrackingCase>& cases) {
    double m = std::numeric_limits<double>::infinity();
    for (const auto& c : cases) {
      const auto& poses = c.path->poses();
      for (std::size_t i = 0; i < poses.size(); i += 5)  // 10 cm apart: slots are 0.8-1 m deep
        m = std::min(m, slide(*c.world, poses[i], 1.0) + slide(*c.world, poses[i], -1.0));
    }
    return m;
  };
  const double train = minRoom(loadTrackingCases(cfg.training));
  const double held = minRoom(loadTrackingCases(cfg.heldOut));
  EXPECT_NEAR(held, 0.42 - 0.3, 0.01);  // the narrow slot minus the robot's width
  EXPECT_LE(train, held + 0.005) << "no training gap as tight as the held-out slot";
}

TEST(TuningConfig, ErrorsNamePosition) {
  const std::string src = configDir() + "/x.yaml";
  auto err = [&](const std::string& yaml) -> std::string {
    try {
      TuningConfig::fromYamlString(yaml, src);
    } catch (const ParseError& e) {
      return e.what();
    }
    return "";
  };
  const std::string base = smallConfig();
  EXPECT_EQ(err(base), "");
  EXPECT_NE(err("genes:\n  - {name: K_x, bits: 4, min: 0.1, max: 1}\ntraining: []\n")
                .find("is not a parameter of fuzzy"),
            std::string::npos);
  EXPECT_NE(err("genes:\n  - {name: K_v, bits: 4, min: 0, max: 1}\ntraining: []\n")
                .find("> 0"),
            std::string::npos);
  EXPECT_NE(err("genes:\n  - {name: K_v, bits: 4, min: 0.1, max: 1}\n").find("training"),
            std::string::npos);
  const std::string e = err(base + "simulaton: {}\n");
  EXPECT_NE(e.find("unknown key 'simulaton'"), std::string::npos) << e;
  EXPECT_EQ(e.rfind(src + ":", 0), 0U) << e;
}

TEST(FuzzyTuner, GenesMapToGainsAndCostIsConsistent) {
  const FuzzyTuner tuner(
      TuningConfig::fromYamlString(smallConfig(), configDir() + "/small.yaml"));
  const Gains g = tuner.gainsOf({0.6, 2.5});
  EXPECT_EQ(g.Kv, 0.6);
  EXPECT_EQ(g.Komega, 2.5);
  EXPECT_EQ(g.Kd, Gains().Kd);  // not a gene: keeps the base value
  const double c = tuner.cost({0.6, 2.5});
  EXPECT_GT(c, 0.0);
  EXPECT_EQ(c, tuner.cost({0.6, 2.5}));  // deterministic
  EXPECT_EQ(c, tuner.training().cost(tuner.fuzzyMaker(g)));
  // A robot that barely moves times out: far worse than a reasonable speed.
  EXPECT_GT(tuner.cost({0.2, 0.5}), c);
}

TEST(FuzzyTuner, ShortRunIsReproducibleAcrossThreadsAndConsistent) {
  TuningConfig cfg = TuningConfig::fromYamlString(smallConfig(), configDir() + "/small.yaml");
  cfg.ga.threads = 1;
  const GaResult r1 = FuzzyTuner(cfg).run();
  cfg.ga.threads = 2;
  const FuzzyTuner tuner2(cfg);
  const GaResult r2 = tuner2.run();
  ASSERT_EQ(r1.history.size(), 3U);
  for (std::size_t g = 0; g < 3; ++g) {
    EXPECT_EQ(r1.history[g].bestFitness, r2.history[g].bestFitness);
    EXPECT_EQ(r1.history[g].averageFitness, r2.history[g].averageFitness);
  }
  EXPECT_EQ(r1.best, r2.best);
  EXPECT_EQ(r1.bestCost, tuner2.cost(r1.bestGenes));
  // Elitism: the best never gets worse.
  EXPECT_GE(r1.history[2].bestFitness, r1.history[0].bestFitness);
}
