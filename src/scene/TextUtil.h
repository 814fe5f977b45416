// Private helpers shared by the scene loaders: whole-file reads and number formatting.
#pragma once

#include <string>
#include <string_view>

#include "wmrnav/core/Text.h"

namespace wmrnav::detail {

/// Reads a whole file into memory (binary). Throws ParseError(path, "", ...) when unreadable,
/// not a regular file (a FIFO would block forever) or above kMaxInputFileBytes.
std::string readFile(const std::string& path);

// The strict number parses live in core (YamlFile uses them too).
using wmrnav::parseDouble;
using wmrnav::parseInt;
using wmrnav::trim;

/// Short form of a number for messages, "%.6g" (std::to_string prints 1e300 with 300 digits).
std::string g6(double v);
/// Lower-case file extension including the dot (".yaml"), empty when none.
std::string extensionOf(const std::string& path);

}  // namespace wmrnav::detail
