// Private: loading FLL text with fuzzylite, turning its exceptions into wmrnav::ParseError.
#pragma once

#include <fl/Headers.h>

#include <memory>
#include <string>

namespace wmrnav::detail {

/// Whole file as text; ParseError(path, "", ...) when unreadable.
std::string readTextFile(const std::string& path);
/// Imports FLL text with fl::FllImporter and checks Engine::isReady(). Serialised by a mutex
/// because fuzzylite's factories are process-wide singletons.
std::unique_ptr<fl::Engine> importFll(const std::string& fll, const std::string& source);

}  // namespace wmrnav::detail
