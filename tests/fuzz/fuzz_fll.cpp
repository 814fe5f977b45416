// FLL rule bases: fuzzylite's importer (wrapped) and the compiled engine's own parser.
#include "FuzzCommon.h"
#include "wmrnav/control/FuzzyEngine.h"
#include "wmrnav/control/FuzzyliteEngine.h"
WMRNAV_FUZZ_TARGET(const std::string t = wmrnav::fuzz::asText(data, size); try {
  (void)wmrnav::FuzzyliteEngine::fromFllString(t, "fuzz.fll");
} catch (const wmrnav::Error&){}(void)wmrnav::CompiledFuzzyEngine::fromFllString(t))
