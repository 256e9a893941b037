#pragma once

#include <opencv2/core/mat.hpp>

#include <filesystem>
#include <string>

// The figures' font, DejaVu Sans from Debian's fonts-dejavu-core, in every
// back end: OpenCV's FreeType renderer for the PNG, cairo for SVG and PDF.
namespace tandem::render {

// The font file; throws RuntimeFailure naming the file and the package
// when it is missing.
std::filesystem::path FontFile(bool bold);

// Text drawn by OpenCV's FreeType module into an image, the baseline's left
// end at `origin`. Loaded once per process; calls are serialised, since one
// FreeType face is shared.
void DrawRasterText(cv::Mat& image, const std::string& text, cv::Point origin, double size_px, const cv::Scalar& colour,
                    bool bold);

}  // namespace tandem::render
