// Strict number parsing shared by the file readers (scene loaders, YamlFile): the whole
// (trimmed) text must be the number, so "1.5m" or "0,5" is an error, not 1 or 0.
#pragma once

#include <string_view>

namespace wmrnav {

std::string_view trim(std::string_view s);
/// False on any junk, overflow or (for doubles) a non-finite value.
bool parseInt(std::string_view s, long long& out);
bool parseDouble(std::string_view s, double& out);

}  // namespace wmrnav
