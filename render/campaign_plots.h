#pragma once

#include <filesystem>
#include <vector>

#include "render/figure_file.h"

// A campaign's figures, from the files `tandem campaign report` writes
// (report.csv, runs.csv): the ratio to worst-case against each swept
// parameter with its 95 % interval, and box plots of the total per method.
namespace tandem::render {

// Draws into `campaign_dir`/plots, each figure in `formats`, and returns the
// files written.
std::vector<std::filesystem::path> DrawCampaignPlots(const std::filesystem::path& campaign_dir,
                                                     const FigureFormats& formats = {});

}  // namespace tandem::render
