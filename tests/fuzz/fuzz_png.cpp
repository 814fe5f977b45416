// PNG occupancy images (our CRC/size checks, then stb_image).
#include "FuzzCommon.h"
#include "wmrnav/scene/SceneLoader.h"
WMRNAV_FUZZ_TARGET((void)wmrnav::loadScene(wmrnav::fuzz::writeInput(data, size, "in.png")))
