#pragma once

#include <filesystem>

#include "render/run_data.h"

namespace tandem::render {

constexpr double kVideoFps = 25.0;

// An MP4 (OpenCV's FFmpeg backend), one frame per step at 25 fps: a
// top-down view that follows the platoon, vehicles to scale and labelled,
// the base stations, packets in flight, a heads-up display and a strip chart
// of the gaps. Positions are SUMO's, so a curved road is drawn as it is.
void RenderVideo(const RunData& run, const std::filesystem::path& file);

}  // namespace tandem::render
