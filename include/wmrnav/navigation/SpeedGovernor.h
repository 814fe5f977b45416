// Fuzzy speed governor around any tracker: (predicted gap, closing speed) -> scale of the
// commanded wheel speeds, from an FLL file (default config/navigation/speed_governor.fll)
// evaluated with CompiledFuzzyEngine. The controllers themselves are not touched.
#pragma once

#include <memory>
#include <string>

#include "wmrnav/control/FuzzyEngine.h"

namespace wmrnav {

class SpeedGovernor {
 public:
  /// Empty path: the default FLL. Throws ParseError for a bad file, InvalidArgument when the
  /// engine lacks inputs `gap`, `closing` or output `scale`.
  explicit SpeedGovernor(const std::string& fllPath = "");
  /// Speed scale in [0, 1]; gap [m] and closing [m/s] are clamped to the inputs' ranges.
  double scale(double gap, double closing) const;
  static std::string defaultPath();

 private:
  std::shared_ptr<const CompiledFuzzyEngine> engine_;
  int gap_ = 0, closing_ = 1, out_ = 0;
};

}  // namespace wmrnav
