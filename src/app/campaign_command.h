#pragma once

#include <optional>
#include <string>

// `tandem campaign` and `tandem campaign report` (docs/campaigns.md).
namespace tandem::app {

struct CampaignFlags {
  std::string file;
  std::string out_dir;      // default: out/campaigns/<name>
  std::optional<int> jobs;  // default: the number of cores (1 per rank under MPI)
  bool resume{false};
  bool force{false};
  bool quiet{false};
  std::string figure_formats{"png,svg,pdf"};  // --format
};

int CampaignCommand(const CampaignFlags& flags);
// by: a grid path to pool the variants by (empty: none).
int CampaignReportCommand(const std::string& dir, bool quiet, const std::string& figure_formats,
                          const std::string& by = "");

}  // namespace tandem::app
