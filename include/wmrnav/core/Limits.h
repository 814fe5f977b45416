// Documented ceilings on what the library accepts (docs/hardening.md). Everything that enters
// (files, CLI flags, planner parameters) is checked against these before any allocation, so a
// hostile or mistyped value gets a one-line error instead of an overflow, a hang or bad_alloc.
#pragma once

#include <cstdint>

namespace wmrnav::limits {

/// Largest |coordinate| of any scene point, bound, obstacle or footprint vertex [m]
/// (1000 km: far beyond any mobile-robot map, far below where double arithmetic loses metres).
constexpr double kMaxCoordinate = 1e6;
/// Largest planning time limit [s] (about 11.6 days; OMPL converts seconds to a chrono duration,
/// which overflows near 1e10 s).
constexpr double kMaxTimeLimit = 1e6;
/// Largest safety margin [m].
constexpr double kMaxMargin = 1e3;
/// Largest worker-thread count (tune, bench): above it threads cost memory and PIDs, not speed.
constexpr unsigned kMaxThreads = 1024;
/// Default memory budget for one grid/lattice-sized allocation [bytes]: sized for a 24 GB machine
/// with room for the rest of the process (WMRNAV_MAX_MEMORY overrides, e.g. "8G").
constexpr std::uint64_t kDefaultMaxMemory = 16ULL << 30;

}  // namespace wmrnav::limits
