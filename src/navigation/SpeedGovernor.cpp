#include "wmrnav/navigation/SpeedGovernor.h"

#include <algorithm>
#include <vector>

#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {

std::string SpeedGovernor::defaultPath() {
  return FuzzyController::configPath("navigation/speed_governor.fll");
}

SpeedGovernor::SpeedGovernor(const std::string& fllPath) {
  const std::string path = fllPath.empty() ? defaultPath() : fllPath;
  engine_ = std::make_shared<CompiledFuzzyEngine>(CompiledFuzzyEngine::fromFllFile(path));
  gap_ = engine_->inputIndex("gap");
  closing_ = engine_->inputIndex("closing");
  out_ = engine_->outputIndex("scale");
  if (gap_ < 0 || closing_ < 0 || out_ < 0 || engine_->numInputs() != 2)
    throw InvalidArgument(path +
                          ": speed governor needs exactly the inputs 'gap' and 'closing' and "
                          "an output 'scale'");
}

double SpeedGovernor::scale(double gap, double closing) const {
  double in[2];
  const auto& g = engine_->input(gap_);
  const auto& c = engine_->input(closing_);
  in[gap_] = std::clamp(gap, g.min, g.max);
  in[closing_] = std::clamp(closing, c.min, c.max);
  std::vector<double> out(engine_->numOutputs());
  engine_->evaluate(in, out.data());
  return std::clamp(engine_->calibrate(out_, out[out_]), 0.0, 1.0);
}

}  // namespace wmrnav
