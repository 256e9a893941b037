#include "render/fonts.h"

#include <opencv2/freetype.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <mutex>

#include "core/errors.h"
#include "render/canvas.h"

#ifndef TANDEM_FONT_DIR
#define TANDEM_FONT_DIR "/usr/share/fonts/truetype/dejavu"
#endif

namespace tandem::render {
namespace {

// FreeType takes whole pixel sizes.
int PixelSize(double size_px) { return std::max(1, static_cast<int>(std::lround(size_px))); }

class RasterFonts {
 public:
  static RasterFonts& Get() {
    static RasterFonts fonts;
    return fonts;
  }
  cv::freetype::FreeType2& Face(bool bold) {
    cv::Ptr<cv::freetype::FreeType2>& face = bold ? bold_ : regular_;
    if (!face) {
      face = cv::freetype::createFreeType2();
      face->loadFontData(FontFile(bold).string(), 0);
    }
    return *face;
  }
  std::mutex& mutex() { return mutex_; }

 private:
  std::mutex mutex_;
  cv::Ptr<cv::freetype::FreeType2> regular_;
  cv::Ptr<cv::freetype::FreeType2> bold_;
};

}  // namespace

std::filesystem::path FontFile(bool bold) {
  const std::filesystem::path file =
      std::filesystem::path(TANDEM_FONT_DIR) / (bold ? "DejaVuSans-Bold.ttf" : "DejaVuSans.ttf");
  if (!std::filesystem::is_regular_file(file)) {
    throw RuntimeFailure("the figures' font " + file.string() +
                         " is missing: install Debian's fonts-dejavu-core (scripts/install-deps.sh)");
  }
  return file;
}

void DrawRasterText(cv::Mat& image, const std::string& text, cv::Point origin, double size_px, const cv::Scalar& colour,
                    bool bold) {
  RasterFonts& fonts = RasterFonts::Get();
  const std::lock_guard lock(fonts.mutex());
  // bottomLeftOrigin = true: OpenCV's FreeType then takes `origin` as the baseline's left end.
  fonts.Face(bold).putText(image, text, origin, PixelSize(size_px), colour, cv::FILLED, cv::LINE_AA, true);
}

cv::Size2d MeasureText(const std::string& text, double size_px, bool bold) {
  if (text.empty()) return {0.0, 0.0};
  RasterFonts& fonts = RasterFonts::Get();
  const std::lock_guard lock(fonts.mutex());
  int baseline = 0;
  const cv::Size size = fonts.Face(bold).getTextSize(text, PixelSize(size_px), cv::FILLED, &baseline);
  return {static_cast<double>(size.width), static_cast<double>(size.height)};
}

}  // namespace tandem::render
