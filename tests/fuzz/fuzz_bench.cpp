// Benchmark config YAML (scenes it names are loaded: the project's maps through ../../maps).
#include "FuzzCommon.h"
#include "wmrnav/bench/BenchmarkConfig.h"
WMRNAV_FUZZ_TARGET((void)wmrnav::loadBenchmarkConfig(wmrnav::fuzz::writeInput(data, size,
                                                                              "bench.yaml")))
