#include "wmrnav/control/ControllerFactory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>

#include "wmrnav/control/FuzzyController.h"
#include "wmrnav/core/Error.h"
#include "wmrnav/core/Files.h"
#include "wmrnav/core/Yaml.h"

namespace wmrnav {
namespace {

void readNumbers(const std::string& yaml, const std::string& source,
                 const std::vector<std::pair<std::string, double*>>& fields) {
  readNumberMap(parseYaml(yaml, source), source, "parameters", {fields.begin(), fields.end()},
                [](const std::string&, double v) {
                  return std::isfinite(v) && v >= 0.0 ? "" : "must be finite and >= 0";
                });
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

std::string defaultParamsPath(const std::string& name) {
  return FuzzyController::configPath("gains/" + (name == "fuzzy" ? std::string("default") : name) +
                                     ".yaml");
}

std::vector<std::pair<std::string, double*>> numberFields(PurePursuitOptions& o) {
  return {{"desired_speed", &o.desiredSpeed},
          {"lookahead", &o.lookahead},
          {"lookahead_time", &o.lookaheadTime},
          {"min_lookahead", &o.minLookahead},
          {"max_lookahead", &o.maxLookahead}};
}

std::vector<std::pair<std::string, double*>> numberFields(KanayamaOptions& o) {
  return {{"reference_speed", &o.referenceSpeed},
          {"k_x", &o.Kx},
          {"k_y", &o.Ky},
          {"k_theta", &o.Ktheta},
          {"max_reference_yaw_rate", &o.maxReferenceYawRate},
          {"max_lead", &o.maxLead}};
}

PurePursuitOptions purePursuitOptionsFromYaml(const std::string& yaml, const std::string& source,
                                              PurePursuitOptions o) {
  double scaled = o.velocityScaledLookahead ? 1.0 : 0.0;
  auto fields = numberFields(o);
  fields.emplace_back("velocity_scaled_lookahead", &scaled);
  readNumbers(yaml, source, fields);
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
  readNumbers(yaml, source, numberFields(o));
  return o;
}

std::string toYaml(const KanayamaOptions& o) {
  KanayamaOptions copy = o;
  const auto fields = numberFields(copy);
  std::vector<std::pair<const char*, double>> kv;
  for (const auto& [name, value] : fields) kv.emplace_back(name.c_str(), *value);
  return numbers("# Kanayama parameters (wmrnav::KanayamaOptions)\n", kv);
}

std::vector<std::string> controllerNames() {
  return {"fuzzy", "fuzzy_ff", "pure_pursuit", "kanayama"};
}

namespace {
// Parsed once per process and file: controllers are made per simulation.
std::string cachedParamsText(const std::string& file) {
  static std::mutex mutex;
  static std::map<std::string, std::string> texts;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = texts.find(file);
  if (it == texts.end()) it = texts.emplace(file, readWholeFile(file)).first;
  return it->second;
}

std::unique_ptr<Controller> makeBuiltin(const std::string& name, const RobotDescription& robot,
                                        const std::string& paramsFile) {
  const std::string file = paramsFile.empty() ? defaultParamsPath(name) : paramsFile;
  const std::string text = cachedParamsText(file);
  if (name == "fuzzy" || name == "fuzzy_ff")
    return fuzzyFromParams(name, robot, FuzzyParams::fromYamlString(text, file));
  if (name == "pure_pursuit")
    return std::make_unique<PurePursuit>(robot, purePursuitOptionsFromYaml(text, file));
  return std::make_unique<KanayamaController>(robot, kanayamaOptionsFromYaml(text, file));
}
}  // namespace

void registerBuiltinControllers(ControllerRegistry& registry) {
  struct Builtin {
    const char *name, *alias, *description;
  };
  for (const Builtin& b : {
           Builtin{"wmrnav::FuzzyController", "fuzzy",
                   "Mamdani fuzzy tracker (paper Table 2, default gains)"},
           Builtin{"wmrnav::FuzzyFeedForwardController", "fuzzy_ff",
                   "fuzzy tracker + curvature feed-forward (wmrnav extension)"},
           Builtin{"wmrnav::PurePursuit", "pure_pursuit", "regulated pure pursuit"},
           Builtin{"wmrnav::KanayamaController", "kanayama", "Kanayama tracking law"},
       }) {
    const std::string alias = b.alias;
    registry.add(
        b.name,
        [alias](const RobotDescription& robot, const std::string& file) {
          return makeBuiltin(alias, robot, file);
        },
        b.description);
    registry.addAlias(alias, b.name);
  }
}

}  // namespace wmrnav
