// Scene loader throughput. Baseline: reading the same file's bytes into memory (what every
// loader must do anyway), so the ratio shows the parsing overhead on top of I/O.
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "BenchData.h"
#include "wmrnav/scene/ImageMapLoader.h"
#include "wmrnav/scene/MovingAi.h"
#include "wmrnav/scene/RosMapLoader.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/scene/SvgLoader.h"

namespace {

std::string path(const char* rel) { return (wmrnav::bench::dataDir() / rel).string(); }

void readBytes(benchmark::State& st, const std::string& p) {
  for (auto _ : st) {
    std::ifstream in(p, std::ios::binary | std::ios::ate);
    std::string data(static_cast<std::size_t>(in.tellg()), '\0');
    in.seekg(0);
    in.read(data.data(), static_cast<std::streamsize>(data.size()));
    benchmark::DoNotOptimize(data.data());
  }
}

void BM_Read_Boston1024(benchmark::State& st) {
  readBytes(st, path("movingai_street/Boston_1_1024.map"));
}
void BM_MovingAi_Boston1024(benchmark::State& st) {
  const std::string p = path("movingai_street/Boston_1_1024.map");
  for (auto _ : st) benchmark::DoNotOptimize(wmrnav::loadMovingAiMap(p).cellCount());
}
void BM_MovingAiScen_Boston1024(benchmark::State& st) {
  const std::string p = path("movingai_street/Boston_1_1024.map.scen");
  for (auto _ : st) benchmark::DoNotOptimize(wmrnav::loadMovingAiScenarios(p).size());
}
void BM_Read_RosWarehouse(benchmark::State& st) { readBytes(st, path("ros/warehouse.pgm")); }
void BM_RosMap_Warehouse(benchmark::State& st) {
  const std::string p = path("ros/warehouse.yaml");
  for (auto _ : st) benchmark::DoNotOptimize(wmrnav::loadRosMap(p).cellCount());
}
void BM_Read_Freiburg(benchmark::State& st) { readBytes(st, path("image/freiburg.png")); }
void BM_Image_Freiburg(benchmark::State& st) {
  const std::string p = path("image/freiburg.png");
  for (auto _ : st) benchmark::DoNotOptimize(wmrnav::loadImageMap(p).cellCount());
}
void BM_Read_SvgWarehouse(benchmark::State& st) { readBytes(st, path("polygon/warehouse.svg")); }
void BM_Svg_Warehouse(benchmark::State& st) {
  const std::string p = path("polygon/warehouse.svg");
  for (auto _ : st) benchmark::DoNotOptimize(wmrnav::loadSvgObstacles(p).size());
}
void BM_Yaml_Default(benchmark::State& st) {
  const std::string p = wmrnav::bench::projectMap("default.yaml").string();
  for (auto _ : st) benchmark::DoNotOptimize(wmrnav::loadScene(p).obstacles.size());
}

}  // namespace

BENCHMARK(BM_Read_Boston1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MovingAi_Boston1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MovingAiScen_Boston1024)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Read_RosWarehouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RosMap_Warehouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Read_Freiburg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Image_Freiburg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Read_SvgWarehouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Svg_Warehouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Yaml_Default)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
