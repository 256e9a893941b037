#pragma once

#include <filesystem>
#include <vector>

// DIR/index.html for a run, compare or campaign folder (docs/outputs.md
// "index.html"): one static page, with no external resources, that shows
// the summary and health, the results table, every figure, the video, the
// resolved scenario and provenance, and links to the raw files. Drawn from
// the folder's files only, like the plots. A campaign's runs get a page
// each under DIR/pages/, since their folders are the campaign's.
namespace tandem::render {

// The pages written: index.html first. InputError for a folder that holds
// no Tandem run, compare or campaign.
std::vector<std::filesystem::path> WriteHtmlReport(const std::filesystem::path& dir);

}  // namespace tandem::render
