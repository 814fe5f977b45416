// SVG footprints.
#include "FuzzCommon.h"
#include "wmrnav/scene/SvgLoader.h"
WMRNAV_FUZZ_TARGET((void)wmrnav::loadSvgFootprint(wmrnav::fuzz::writeInput(data, size, "fp.svg")))
