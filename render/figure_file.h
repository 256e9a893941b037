#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "render/canvas.h"

// Which files a figure is written as, and the writing.
namespace tandem::render {

struct FigureFormats {
  bool png{true};
  bool svg{true};
  bool pdf{true};
};

// "png,svg,pdf", any non-empty subset in any order; nullopt for anything else.
std::optional<FigureFormats> ParseFigureFormats(const std::string& list);
std::string FigureFormatsText(const FigureFormats& formats);

// Writes `stem`.png, .svg and .pdf as `formats` asks, each whole or not at
// all (an interrupted render never leaves a truncated figure in place of an
// earlier one), and returns them.
std::vector<std::filesystem::path> SaveFigure(const Canvas& canvas, const std::filesystem::path& stem,
                                              const FigureFormats& formats);

}  // namespace tandem::render
