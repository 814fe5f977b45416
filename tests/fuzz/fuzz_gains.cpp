// Fuzzy tracker gains YAML.
#include "FuzzCommon.h"
#include "wmrnav/control/Gains.h"
WMRNAV_FUZZ_TARGET((void)wmrnav::Gains::fromYamlString(wmrnav::fuzz::asText(data, size),
                                                       "fuzz.yaml"))
