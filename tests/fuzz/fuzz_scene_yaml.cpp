// Native wmrnav scene YAML (and, through the same entry, YAML footprints).
#include "FuzzCommon.h"
#include "wmrnav/scene/SceneLoader.h"
#include "wmrnav/scene/YamlSceneLoader.h"
WMRNAV_FUZZ_TARGET(const std::string p = wmrnav::fuzz::writeInput(data, size, "scene.yaml"); try {
  (void)wmrnav::loadYamlScene(p);
} catch (const wmrnav::Error&){}(void)wmrnav::loadYamlFootprint(p))
