#include "wmrnav/control/FuzzyliteEngine.h"

#include <fstream>
#include <mutex>
#include <sstream>

#include "FllLoad.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace detail {

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ParseError(path, "", "read error");
  return ss.str();
}

std::unique_ptr<fl::Engine> importFll(const std::string& fll, const std::string& source) {
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<fl::Engine> engine;
  try {
    fl::FllImporter importer;
    engine.reset(importer.fromString(fll));
  } catch (const std::exception& e) {
    // fuzzylite's messages name the offending line's content but not its number.
    std::string msg = e.what();
    // fuzzylite appends "\n{at ::toScalar() [line:911]}" (its own source position): one line.
    if (const auto at = msg.find("\n{at "); at != std::string::npos) msg.erase(at);
    for (char& c : msg)
      if (c == '\n') c = ' ';
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    throw ParseError(source, "", "fuzzylite: " + msg);
  }
  std::string status;
  if (!engine || !engine->isReady(&status)) {
    while (!status.empty() && status.back() == '\n') status.pop_back();
    for (char& c : status)
      if (c == '\n') c = ';';
    throw ParseError(source, "", "engine not ready: " + status);
  }
  return engine;
}

}  // namespace detail

struct FuzzyliteEngine::Impl {
  std::unique_ptr<fl::Engine> engine;
};

FuzzyliteEngine::FuzzyliteEngine(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FuzzyliteEngine::~FuzzyliteEngine() = default;
FuzzyliteEngine::FuzzyliteEngine(FuzzyliteEngine&&) noexcept = default;
FuzzyliteEngine& FuzzyliteEngine::operator=(FuzzyliteEngine&&) noexcept = default;

FuzzyliteEngine FuzzyliteEngine::fromFllFile(const std::string& path) {
  return fromFllString(detail::readTextFile(path), path);
}

FuzzyliteEngine FuzzyliteEngine::fromFllString(const std::string& fll, const std::string& source) {
  auto impl = std::make_unique<Impl>();
  impl->engine = detail::importFll(fll, source);
  return FuzzyliteEngine(std::move(impl));
}

std::size_t FuzzyliteEngine::numInputs() const { return impl_->engine->numberOfInputVariables(); }
std::size_t FuzzyliteEngine::numOutputs() const { return impl_->engine->numberOfOutputVariables(); }

void FuzzyliteEngine::evaluate(const double* inputs, double* outputs) {
  fl::Engine& e = *impl_->engine;
  for (std::size_t i = 0; i < e.numberOfInputVariables(); ++i)
    e.getInputVariable(i)->setValue(inputs[i]);
  e.process();
  for (std::size_t i = 0; i < e.numberOfOutputVariables(); ++i)
    outputs[i] = e.getOutputVariable(i)->getValue();
}

}  // namespace wmrnav
