// The one YAML access layer (yaml-cpp underneath) every reader shares — scene files, ROS map
// YAML, benchmark and tuning configs, parameter files: parse errors and bad values become
// ParseError naming the file and the 1-based line (and column) of the offending node.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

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

/// A parsed YAML document and its file name: typed reads of its nodes, each failing with
/// ParseError "file:line:column: <what>: <problem>". Numbers are parsed strictly (the whole
/// scalar, finite), so "1.5m" and ".nan" are errors rather than 1.5 and NaN.
class YamlFile {
 public:
  /// Reads (readWholeFile: regular file, size limit) and parses; syntax errors become
  /// ParseError at the parser's mark ("YAML syntax error: ...").
  explicit YamlFile(std::string path);
  /// A document already parsed (by the caller, or a node of another reader's file), for
  /// messages and relative paths.
  YamlFile(std::string path, YAML::Node root) : path_(std::move(path)), root_(std::move(root)) {}

  const std::string& path() const { return path_; }
  const YAML::Node& root() const { return root_; }

  /// "line:column" of a node (1-based); empty when the node carries no position.
  static std::string position(const YAML::Node& n) { return yamlPosition(n); }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;
  /// An error about the file as a whole (no position).
  [[noreturn]] void fail(const std::string& message) const;

  /// Requires a map and rejects keys not in `allowed` and duplicate keys (yaml-cpp keeps both
  /// entries of a repeated key; "first wins" would hide a typo).
  void requireMap(const YAML::Node& n, const std::string& what,
                  std::initializer_list<const char*> allowed) const;
  /// Required child (`what` names it in errors), failing at the parent's position.
  YAML::Node required(const YAML::Node& parent, const char* key, const std::string& what) const;
  /// A map key: must be a plain scalar, not a list or map.
  std::string key(const YAML::Node& k, const std::string& what) const;

  double number(const YAML::Node& n, const std::string& what) const;
  /// An integer in [lo, hi]: rejects fractions ("2.7"), exponents beyond the range ("1e308")
  /// and values that would wrap in the target type ("4294967297" for a 32-bit count).
  long long integer(const YAML::Node& n, const std::string& what, long long lo, long long hi) const;
  /// true/false (YAML spellings) or 0/1.
  bool boolean(const YAML::Node& n, const std::string& what) const;
  /// A non-empty scalar.
  std::string string(const YAML::Node& n, const std::string& what) const;
  /// A sequence of minSize..maxSize numbers.
  std::vector<double> numbers(const YAML::Node& n, const std::string& what, std::size_t minSize,
                              std::size_t maxSize) const;
  /// A sequence of [x, y] pairs.
  std::vector<Eigen::Vector2d> points(const YAML::Node& n, const std::string& what) const;

  /// Resolves a path named in this file against the file's folder.
  std::string resolve(const std::string& rel) const;
  /// A path value: ${VAR} expanded from the environment (an unset one is an error), then
  /// resolved against the file's folder.
  std::string filePath(const YAML::Node& n, const std::string& what) const;

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace wmrnav
