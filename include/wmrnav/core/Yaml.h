// The YAML access primitives every reader shares (yaml-cpp underneath): parse errors and bad
// values become ParseError naming the file and the 1-based line (and column) of the node.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

namespace wmrnav {

/// Parses YAML text from `source` (a file name, for messages); a syntax error throws
/// ParseError(source, line of the error).
YAML::Node parseYaml(const std::string& text, const std::string& source);

/// 1-based line of a node; 0 when it carries no position.
int yamlLine(const YAML::Node& n);
/// "line:column" (1-based) of a node; empty when it carries no position.
std::string yamlPosition(const YAML::Node& n);

/// Checks one value read by readNumberMap: "" when fine, else the problem ("must be >= 0").
using NumberCheck = std::function<std::string(const std::string& key, double value)>;

/// A flat map of named numbers onto fields (parameter files, disturbance profiles). An empty
/// document leaves the fields as they are. ParseError (source, line) for: not a map ("<what>:
/// expected a map"), an unknown key (listing the known ones), a repeated key, a value that is
/// not a number ("<key>: expected a number"), or one `check` rejects ("<key> <problem>").
void readNumberMap(const YAML::Node& root, const std::string& source, const std::string& what,
                   const std::map<std::string, double*>& fields, const NumberCheck& check);

}  // namespace wmrnav
