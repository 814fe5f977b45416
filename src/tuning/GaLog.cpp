#include "wmrnav/tuning/GaLog.h"

#include <cmath>
#include <cstdio>

namespace wmrnav {
namespace {
// 10 significant digits: readable, and enough to compare runs by eye or script.
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

GaCsvLog::GaCsvLog(std::ostream& out, const BinaryEncoding& encoding)
    : out_(out), encoding_(encoding) {
  out_ << header(encoding_) << '\n';
  out_.flush();
}

std::string GaCsvLog::header(const BinaryEncoding& encoding) {
  std::string h = "generation,best,average,worst,cost";
  for (const auto& g : encoding.genes()) h += "," + g.name;
  h += ",best_ever,evaluations,chromosome";
  return h;
}

void GaCsvLog::write(const GenerationStats& s) {
  out_ << s.generation << ',' << num(s.bestFitness) << ',' << num(s.averageFitness) << ','
       << num(s.worstFitness) << ',' << num(s.bestCost);
  for (double x : s.bestGenes) out_ << ',' << num(x);
  out_ << ',' << num(s.bestEverFitness) << ',' << s.evaluations << ',';
  for (auto b : s.bestChromosome) out_ << (b ? '1' : '0');
  out_ << '\n';
  out_.flush();
}

void writeGaCsv(std::ostream& out, const BinaryEncoding& encoding, const GaResult& result) {
  GaCsvLog log(out, encoding);
  for (const auto& s : result.history) log.write(s);
}

}  // namespace wmrnav
