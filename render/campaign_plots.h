#pragma once

#include <filesystem>
#include <vector>

// A campaign's figures, from the files `tandem campaign report` writes
// (report.csv, runs.csv): the ratio to worst-case against each swept
// parameter with its 95 % interval, and box plots of the total per method.
namespace tandem::render {

// Draws into `campaign_dir`/plots and returns the files written.
std::vector<std::filesystem::path> DrawCampaignPlots(const std::filesystem::path& campaign_dir);

}  // namespace tandem::render
