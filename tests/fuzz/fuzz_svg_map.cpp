// Bench-MR SVG maps (obstacles).
#include "FuzzCommon.h"
#include "wmrnav/scene/SvgLoader.h"
WMRNAV_FUZZ_TARGET((void)wmrnav::loadSvgObstacles(wmrnav::fuzz::writeInput(data, size, "in.svg")))
