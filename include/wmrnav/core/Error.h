// Typed exceptions of the wmrnav library. Planners never throw out of solve(); everything that
// reads files or validates input does, with enough context to find the problem.
#pragma once

#include <stdexcept>
#include <string>

namespace wmrnav {

/// Base of all wmrnav exceptions.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// A malformed input file. what() reads "file:position: message", e.g.
/// "maps/a.yaml:12: robot.footprint: expected a list of [x, y] pairs".
class ParseError : public Error {
 public:
  /// @param position human-readable place in the file: "12", "12:5", "<path id='p3'> (line 40)";
  ///        empty when the whole file is at fault (missing, unreadable, truncated).
  ParseError(std::string file, std::string position, std::string message);
  /// Convenience for line-based formats (line is 1-based; 0 = no line).
  ParseError(std::string file, int line, std::string message);

  const std::string& file() const noexcept { return file_; }
  const std::string& position() const noexcept { return position_; }
  const std::string& message() const noexcept { return message_; }

 private:
  std::string file_, position_, message_;
};

/// Invalid geometry (degenerate or self-intersecting polygon, non-finite coordinates, ...).
class GeometryError : public Error {
 public:
  explicit GeometryError(const std::string& what) : Error(what) {}
};

/// A caller passed an argument outside its documented domain.
class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& what) : Error(what) {}
};

}  // namespace wmrnav
