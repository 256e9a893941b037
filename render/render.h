#pragma once

#include <filesystem>
#include <vector>

// `tandem render`: plots and video from the files a run wrote, so any run,
// old or new, can be drawn without simulating again.
namespace tandem::render {

struct RenderResult {
  std::vector<std::filesystem::path> plots;
  std::vector<std::filesystem::path> videos;
};

// A run folder (steps.csv, summary.json, ...) or a compare folder
// (comparison.json and one folder per method). Writes DIR/plots/*.png and
// DIR/video/*.mp4. Throws InputError for missing or malformed files.
RenderResult RenderFolder(const std::filesystem::path& dir);

}  // namespace tandem::render
