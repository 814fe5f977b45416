// PGM (P2/P5) occupancy images.
#include "FuzzCommon.h"
#include "wmrnav/scene/SceneLoader.h"
WMRNAV_FUZZ_TARGET((void)wmrnav::loadScene(wmrnav::fuzz::writeInput(data, size, "in.pgm")))
