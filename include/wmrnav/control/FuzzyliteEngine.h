// The reference evaluator: the FLL engine run by fuzzylite itself. Used to validate
// CompiledFuzzyEngine and in benchmarks; not for the control loop (slow, and not thread-safe:
// fuzzylite engines hold their values in mutable state — one instance per thread).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace wmrnav {

class FuzzyliteEngine {
 public:
  /// Throws ParseError naming the file when fuzzylite rejects it or the engine is not ready.
  static FuzzyliteEngine fromFllFile(const std::string& path);
  static FuzzyliteEngine fromFllString(const std::string& fll, const std::string& source = "<fll>");
  ~FuzzyliteEngine();
  FuzzyliteEngine(FuzzyliteEngine&&) noexcept;
  FuzzyliteEngine& operator=(FuzzyliteEngine&&) noexcept;

  std::size_t numInputs() const;
  std::size_t numOutputs() const;
  /// Sets the inputs, runs Engine::process() and reads the outputs (same order as the FLL).
  void evaluate(const double* inputs, double* outputs);

 private:
  struct Impl;
  explicit FuzzyliteEngine(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace wmrnav
