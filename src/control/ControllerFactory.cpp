#include "wmrnav/control/ControllerFactory.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {

// A flat YAML map of numbers onto named fields; unknown keys and non-numbers are ParseErrors.
void readNumbers(const std::string& yaml, const std::string& source,
                 const std::map<std::string, double*>& fields) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ParseError(source, e.mark.is_null() ? 0 : e.mark.line + 1, e.msg);
  }
  if (root.IsNull()) return;
  if (!root.IsMap()) throw ParseError(source, 1, "expected a map of parameters");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const int line = kv.first.Mark().is_null() ? 0 : kv.first.Mark().line + 1;
    auto it = fields.find(key);
    if (it == fields.end()) {
      std::string known;
      for (const auto& [k, _] : fields) known += (known.empty() ? "" : ", ") + k;
      throw ParseError(source, line, "unknown key '" + key + "' (" + known + ")");
    }
    try {
      *it->second = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw ParseError(source, line, key + ": expected a number");
    }
    if (!std::isfinite(*it->second) || *it->second < 0.0)
      throw ParseError(source, line, key + " must be finite and >= 0");
  }
}

std::string numbers(const char* header, const std::vector<std::pair<const char*, double>>& kv) {
  std::string out = header;
  char buf[96];
  for (const auto& [k, v] : kv) {
    std::snprintf(buf, sizeof buf, "%s: %.17g\n", k, v);
    out += buf;
  }
  return out;
}

std::unique_ptr<Controller> fuzzyFromParams(const std::string& name, const RobotDescription& robot,
                                            const FuzzyParams& p) {
  FuzzyControllerOptions opt;
  opt.curvatureFeedForward = name == "fuzzy_ff";
  if (p.lookahead) opt.lookahead = *p.lookahead;
  return std::make_unique<FuzzyController>(robot, p.apply(FuzzyController::defaultEngine()),
                                           p.gains, opt);
}

}  // namespace

std::vector<std::string> controllerNames() {
  return {"fuzzy", "fuzzy_ff", "pure_pursuit", "kanayama"};
}

std::string readParamsFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ParseError(path, "", "cannot open parameter file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string defaultParamsPath(const std::string& name) {
  return FuzzyController::configPath("gains/" + (name == "fuzzy" ? std::string("default") : name) +
                                     ".yaml");
}

PurePursuitOptions purePursuitOptionsFromYaml(const std::string& yaml, const std::string& source,
                                              PurePursuitOptions o) {
  double scaled = o.velocityScaledLookahead ? 1.0 : 0.0;
  readNumbers(yaml, source,
              {{"desired_speed", &o.desiredSpeed},
               {"lookahead", &o.lookahead},
               {"velocity_scaled_lookahead", &scaled},
               {"lookahead_time", &o.lookaheadTime},
               {"min_lookahead", &o.minLookahead},
               {"max_lookahead", &o.maxLookahead}});
  o.velocityScaledLookahead = scaled != 0.0;
  return o;
}

std::string toYaml(const PurePursuitOptions& o) {
  return numbers("# Pure pursuit parameters (wmrnav::PurePursuitOptions)\n",
                 {{"desired_speed", o.desiredSpeed},
                  {"lookahead", o.lookahead},
                  {"velocity_scaled_lookahead", o.velocityScaledLookahead ? 1.0 : 0.0},
                  {"lookahead_time", o.lookaheadTime},
                  {"min_lookahead", o.minLookahead},
                  {"max_lookahead", o.maxLookahead}});
}

KanayamaOptions kanayamaOptionsFromYaml(const std::string& yaml, const std::string& source,
                                        KanayamaOptions o) {
  readNumbers(yaml, source,
              {{"reference_speed", &o.referenceSpeed},
               {"k_x", &o.Kx},
               {"k_y", &o.Ky},
               {"k_theta", &o.Ktheta},
               {"max_reference_yaw_rate", &o.maxReferenceYawRate},
               {"max_lead", &o.maxLead}});
  return o;
}

std::string toYaml(const KanayamaOptions& o) {
  return numbers("# Kanayama parameters (wmrnav::KanayamaOptions)\n",
                 {{"reference_speed", o.referenceSpeed},
                  {"k_x", o.Kx},
                  {"k_y", o.Ky},
                  {"k_theta", o.Ktheta},
                  {"max_reference_yaw_rate", o.maxReferenceYawRate},
                  {"max_lead", o.maxLead}});
}

std::unique_ptr<Controller> makeController(const std::string& name, const RobotDescription& robot) {
  return makeController(name, robot, std::string());
}

std::unique_ptr<Controller> makeController(const std::string& name, const RobotDescription& robot,
                                           const std::string& paramsFile) {
  const auto names = controllerNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw InvalidArgument("unknown controller '" + name + "' (known: " + known + ")");
  }
  // Parsed once per process and file: controllers are made per simulation.
  static std::mutex mutex;
  static std::map<std::string, std::string> texts;
  std::string file = paramsFile.empty() ? defaultParamsPath(name) : paramsFile;
  std::string text;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = texts.find(file);
    if (it == texts.end()) it = texts.emplace(file, readParamsFile(file)).first;
    text = it->second;
  }
  if (name == "fuzzy" || name == "fuzzy_ff")
    return fuzzyFromParams(name, robot, FuzzyParams::fromYamlString(text, file));
  if (name == "pure_pursuit")
    return std::make_unique<PurePursuit>(robot, purePursuitOptionsFromYaml(text, file));
  return std::make_unique<KanayamaController>(robot, kanayamaOptionsFromYaml(text, file));
}

}  // namespace wmrnav
