// Private yaml-cpp helpers: every failure becomes a ParseError "file:line:column: message"
// (1-based, from YAML::Mark), and every number is checked to be finite.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <vector>

namespace wmrnav::detail {

class YamlFile {
 public:
  /// Reads and parses; syntax errors become ParseError at the parser's mark.
  explicit YamlFile(std::string path);
  /// A document already parsed (a node of another reader's file), for messages and paths.
  YamlFile(std::string path, YAML::Node root) : path_(std::move(path)), root_(std::move(root)) {}

  const std::string& path() const { return path_; }
  const YAML::Node& root() const { return root_; }

  /// "line:column" of a node (1-based); empty when the node carries no position.
  static std::string position(const YAML::Node& n);
  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;

  /// Requires a map and rejects keys not in `allowed` and duplicate keys.
  void requireMap(const YAML::Node& n, const std::string& what,
                  std::initializer_list<const char*> allowed) const;
  /// Required child (`what` names it in errors), failing at the parent's position.
  YAML::Node required(const YAML::Node& parent, const char* key, const std::string& what) const;

  double number(const YAML::Node& n, const std::string& what) const;
  bool boolean(const YAML::Node& n, const std::string& what) const;
  std::string string(const YAML::Node& n, const std::string& what) const;
  /// A sequence of exactly `size` numbers (size 0 = any length).
  std::vector<double> numbers(const YAML::Node& n, const std::string& what, std::size_t minSize,
                              std::size_t maxSize) const;
  /// A sequence of [x, y] pairs.
  std::vector<Eigen::Vector2d> points(const YAML::Node& n, const std::string& what) const;

  /// Resolves a path named in this file against the file's folder.
  std::string resolve(const std::string& rel) const;

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace wmrnav::detail
