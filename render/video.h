#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "render/run_data.h"

namespace tandem::render {

constexpr double kVideoFps = 25.0;

// An MP4 (OpenCV's FFmpeg backend, H.264 where libx264 is there, else
// MPEG-4 Part 2), one frame per step at 25 fps: a
// top-down view that follows the platoon, vehicles to scale and labelled,
// the base stations, packets in flight, a heads-up display and a strip chart
// of the gaps. Positions are SUMO's, so a curved road is drawn as it is.
// Returns the codec written ("h264" or "mpeg4"); `progress` hears of every
// frame (done, total).
std::string RenderVideo(const RunData& run, const std::filesystem::path& file,
                        const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace tandem::render
