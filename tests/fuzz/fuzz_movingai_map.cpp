// MovingAI .map loader.
#include "FuzzCommon.h"
#include "wmrnav/scene/MovingAi.h"
WMRNAV_FUZZ_TARGET((void)wmrnav::loadMovingAiMap(wmrnav::fuzz::writeInput(data, size, "in.map")))
