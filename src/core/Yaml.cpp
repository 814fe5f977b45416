#include "wmrnav/core/Yaml.h"

#include <set>

#include "wmrnav/core/Error.h"

namespace wmrnav {

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(source, e.mark.is_null() ? 0 : e.mark.line + 1, e.msg);
  }
}

int yamlLine(const YAML::Node& n) {
  if (!n.IsDefined() || n.Mark().is_null()) return 0;
  return n.Mark().line + 1;
}

std::string yamlPosition(const YAML::Node& n) {
  if (!n.IsDefined() || n.Mark().is_null()) return {};
  return std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1);
}

void readNumberMap(const YAML::Node& root, const std::string& source, const std::string& what,
                   const std::map<std::string, double*>& fields, const NumberCheck& check) {
  if (root.IsNull()) return;
  if (!root.IsMap())
    throw ParseError(source, std::max(1, yamlLine(root)), what + ": expected a map");
  std::set<std::string> seen;
  for (const auto& kv : root) {
    const int line = yamlLine(kv.first);
    if (!kv.first.IsScalar())
      throw ParseError(source, line, what + ": a key must be a name, not a list or map");
    const std::string key = kv.first.Scalar();
    auto it = fields.find(key);
    if (it == fields.end()) {
      std::string known;
      for (const auto& [k, _] : fields) known += (known.empty() ? "" : ", ") + k;
      throw ParseError(source, line, "unknown key '" + key + "' (" + known + ")");
    }
    // yaml-cpp keeps both entries of a repeated key; "last wins" would hide a typo.
    if (!seen.insert(key).second) throw ParseError(source, line, "duplicate key '" + key + "'");
    double v = 0.0;
    if (!kv.second.IsScalar() || !YAML::convert<double>::decode(kv.second, v))
      throw ParseError(source, line, key + ": expected a number");
    if (check)
      if (const std::string why = check(key, v); !why.empty())
        throw ParseError(source, line, key + " " + why);
    *it->second = v;
  }
}

}  // namespace wmrnav
