// GA tuning config YAML (relative paths resolve from the project's config/tuning/).
#include "FuzzCommon.h"
#include "wmrnav/tuning/TuningConfig.h"
WMRNAV_FUZZ_TARGET((void)wmrnav::TuningConfig::fromYamlString(wmrnav::fuzz::asText(data, size),
                                                              std::string(WMRNAV_SOURCE_DIR) +
                                                                  "/config/tuning/fuzz.yaml"))
