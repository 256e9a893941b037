#pragma once

#include <opencv2/core/mat.hpp>

#include "render/canvas.h"

// The raster back end: a Canvas drawn by OpenCV, antialiased, on white.
namespace tandem::render {

cv::Mat Rasterize(const Canvas& canvas);

}  // namespace tandem::render
