// Where wmrnav's run-time data lives (config/: fuzzy rule base, default gains, tuning presets;
// maps/: the shipped scenes; python/: the report scripts). Nothing is compiled in: the directory
// is found relative to the code that is running, so an installed prefix can be moved and the
// build tree works without installing.
//
// Lookup: $WMRNAV_SHARE_DIR if set; else, from the folder of the file that holds this code
// (libwmrnav.so, or an executable linking the static modules) upwards, the first
// <dir>/share/wmrnav that has a config/ folder. An install puts the library in <prefix>/lib and
// the data in <prefix>/share/wmrnav; the build tree has build/share/wmrnav (symlinks into the
// source tree, made at configure time).
#pragma once

#include <string>

namespace wmrnav {

/// The share/wmrnav directory. Throws wmrnav::Error naming the library location and the
/// variable to set when none is found.
std::string shareDir();

/// $WMRNAV_CONFIG_DIR if set, else shareDir() + "/config".
std::string configDir();

/// The file this code was loaded from (libwmrnav.so or the executable), absolute; empty if
/// unknown.
std::string codeLocation();

}  // namespace wmrnav
