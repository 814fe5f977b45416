// Pictures of a navigation run: the last frame as PNG (cairo) and all frames as an animated GIF
// (cairo frames, giflib encoder, fixed 6x6x6 colour cube + greys, so no quantiser is needed).
// Drawn: known static obstacles (grey), unknown ones (dashed outline until revealed, then dark
// red), moving obstacles (blue), tracks with their 1/2/3 s predictions (circles of radius
// r + 2 sigma), the current plan (green), the robot footprint (orange) and its trail.
#pragma once

#include <string>

#include "wmrnav/navigation/DynamicScenario.h"
#include "wmrnav/navigation/Navigator.h"

namespace wmrnav {

/// Needs result.frames (NavigatorOptions::frameInterval > 0). Throws Error when a file cannot
/// be written or there are no frames.
void writeNavigationPng(const DynamicScenario& scenario, const NavResult& result,
                        const std::string& path, int widthPx = 800);
/// delay: per frame [s] (GIF resolution 0.01 s).
void writeNavigationGif(const DynamicScenario& scenario, const NavResult& result,
                        const std::string& path, double delay, int widthPx = 640);

}  // namespace wmrnav
