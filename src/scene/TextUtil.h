// Private helpers shared by the scene loaders: whole-file reads and strict number parsing.
#pragma once

#include <string>
#include <string_view>

namespace wmrnav::detail {

/// Reads a whole file into memory (binary). Throws ParseError(path, "", ...) when unreadable,
/// not a regular file (a FIFO would block forever) or above kMaxInputFileBytes.
std::string readFile(const std::string& path);

/// Strict parses: the whole (trimmed) text must be the number. False on any junk or overflow.
bool parseInt(std::string_view s, long long& out);
bool parseDouble(std::string_view s, double& out);

std::string_view trim(std::string_view s);
/// Short form of a number for messages, "%.6g" (std::to_string prints 1e300 with 300 digits).
std::string g6(double v);
/// Lower-case file extension including the dot (".yaml"), empty when none.
std::string extensionOf(const std::string& path);

}  // namespace wmrnav::detail
