#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "render/figure_file.h"

// `tandem render`: plots and video from the files a run wrote, so any run,
// old or new, can be drawn without simulating again.
namespace tandem::render {

struct RenderResult {
  std::size_t figures{};                     // each written in every format asked for
  std::vector<std::filesystem::path> plots;  // every figure file
  std::vector<std::filesystem::path> videos;
  std::vector<std::filesystem::path> tables;  // the results table as CSV, Markdown and LaTeX
  std::vector<std::string> warnings;          // e.g. no H.264 encoder: the video fell back to MPEG-4 Part 2
};

// Told what is being drawn and how far it is (done of total), a few times per
// figure and once per video frame; renders take a while on long runs.
using RenderProgress = std::function<void(const std::string& what, std::size_t done, std::size_t total)>;

// A run folder (steps.csv, summary.json, ...) or a compare folder
// (comparison.json and one folder per method). Writes DIR/plots/*.png, .svg
// and .pdf (as `formats` asks) and DIR/video/*.mp4. Throws InputError for
// missing or malformed files.
RenderResult RenderFolder(const std::filesystem::path& dir, const RenderProgress& progress = {},
                          const FigureFormats& formats = {});

}  // namespace tandem::render
