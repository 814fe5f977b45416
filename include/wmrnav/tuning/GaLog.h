// Per-generation CSV log of a GA run (the data behind the paper's Fig. 15 b/d).
#pragma once

#include <ostream>
#include <string>

#include "wmrnav/tuning/BinaryGA.h"

namespace wmrnav {

/// Writes one CSV row per generation, as soon as the generation is done, so a long run can be
/// watched. Columns: generation,best,average,worst (fitness), cost (of the generation's best),
/// one column per gene (the best chromosome decoded), best_ever, evaluations, chromosome (bits).
class GaCsvLog {
 public:
  /// Writes the header line immediately.
  GaCsvLog(std::ostream& out, const BinaryEncoding& encoding);
  void write(const GenerationStats& s);
  /// The header line (without newline) for an encoding.
  static std::string header(const BinaryEncoding& encoding);

 private:
  std::ostream& out_;
  const BinaryEncoding& encoding_;
};

/// Writes a whole history (header plus one row per generation).
void writeGaCsv(std::ostream& out, const BinaryEncoding& encoding, const GaResult& result);

}  // namespace wmrnav
