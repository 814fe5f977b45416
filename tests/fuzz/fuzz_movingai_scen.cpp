// MovingAI .scen loader.
#include "FuzzCommon.h"
#include "wmrnav/scene/MovingAi.h"
WMRNAV_FUZZ_TARGET((void)wmrnav::loadMovingAiScenarios(wmrnav::fuzz::writeInput(data, size,
                                                                                "in.map.scen")))
