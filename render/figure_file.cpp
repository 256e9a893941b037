#include "render/figure_file.h"

#include <opencv2/imgcodecs.hpp>

#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "render/raster.h"
#include "render/vector.h"

namespace tandem::render {

std::optional<FigureFormats> ParseFigureFormats(const std::string& list) {
  FigureFormats formats{false, false, false};
  if (list.empty() || list.back() == ',') return std::nullopt;
  std::stringstream in(list);
  std::string name;
  bool any = false;
  while (std::getline(in, name, ',')) {
    if (name == "png") {
      formats.png = true;
    } else if (name == "svg") {
      formats.svg = true;
    } else if (name == "pdf") {
      formats.pdf = true;
    } else {
      return std::nullopt;
    }
    any = true;
  }
  if (!any) return std::nullopt;
  return formats;
}

std::string FigureFormatsText(const FigureFormats& formats) {
  std::vector<std::string> names;
  if (formats.png) names.emplace_back("png");
  if (formats.svg) names.emplace_back("svg");
  if (formats.pdf) names.emplace_back("pdf");
  std::string text;
  for (const std::string& name : names) {
    if (!text.empty()) text.push_back(',');
    text.append(name);
  }
  return text;
}

std::vector<std::filesystem::path> SaveFigure(const Canvas& canvas, const std::filesystem::path& stem,
                                              const FigureFormats& formats) {
  std::filesystem::create_directories(stem.parent_path());
  std::vector<std::filesystem::path> written;
  auto path_of = [&](const char* extension) { return std::filesystem::path(stem.string() + extension); };
  if (formats.png) {
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", Rasterize(canvas), png)) {
      throw RuntimeFailure("cannot encode " + path_of(".png").string() + " as PNG");
    }
    WriteFileAtomically(path_of(".png"), std::string(png.begin(), png.end()));
    written.push_back(path_of(".png"));
  }
  if (formats.svg) {
    WriteFileAtomically(path_of(".svg"), DrawVector(canvas, VectorFormat::kSvg));
    written.push_back(path_of(".svg"));
  }
  if (formats.pdf) {
    WriteFileAtomically(path_of(".pdf"), DrawVector(canvas, VectorFormat::kPdf));
    written.push_back(path_of(".pdf"));
  }
  return written;
}

}  // namespace tandem::render
