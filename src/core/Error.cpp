#include "wmrnav/core/Error.h"

namespace wmrnav {
namespace {
std::string compose(const std::string& file, const std::string& position,
                    const std::string& message) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (!position.empty()) s += ":" + position;
  return s + ": " + message;
}
}  // namespace

ParseError::ParseError(std::string file, std::string position, std::string message)
    : Error(compose(file, position, message)),
      file_(std::move(file)),
      position_(std::move(position)),
      message_(std::move(message)) {}

ParseError::ParseError(std::string file, int line, std::string message)
    : ParseError(std::move(file), line > 0 ? std::to_string(line) : std::string(),
                 std::move(message)) {}

}  // namespace wmrnav
