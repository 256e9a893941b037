#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

// `tandem campaign report DIR`: statistics over the seeds of each grid cell
// and method, from the campaign database (docs/campaigns.md).
namespace tandem::campaign {

// A median over seeds with its 95 % bootstrap interval; NaN where no run
// gives a value.
struct Estimate {
  double median{};
  double low{};
  double high{};
  int samples{};
};

struct ReportRow {
  std::string variant;
  std::vector<std::string> grid_values;  // in CampaignReport::grid_paths order
  std::string method;
  int runs{};
  int ok{};
  Estimate total;
  Estimate state_total;
  Estimate ratio;         // total / worst-case's total on the same seed
  Estimate state_ratio;   // the same on the state-only measure
  Estimate latest_ratio;  // total / latest's total on the same seed
  Estimate gap_closed;    // (worst-case - method) / (worst-case - zero-delay), same seed
  int collisions{};
  int fallbacks{};
  // Two or more runs, every seed with the same total: the seeds make no
  // difference to this method here, and more of them add nothing.
  bool seeds_identical{false};
};

struct CampaignReport {
  std::string name;
  std::vector<std::string> grid_paths;
  std::vector<ReportRow> rows;  // variants in order, methods in the campaign's order
};

constexpr int kBootstrapResamples = 2000;
constexpr std::uint64_t kBootstrapSeed = 2018;

// The median of `values` and a percentile bootstrap 95 % interval, from a
// generator seeded with kBootstrapSeed: the same values give the same
// interval on every machine.
Estimate Bootstrap(const std::vector<double>& values);

// One row per variant and method; with `by` (a grid path), one per value of
// that path and method, pooling the other paths and the seeds, and a last
// group "all" that pools every variant. Throws InputError for a `by` that
// is not a grid path.
CampaignReport BuildReport(const std::filesystem::path& out_dir, const std::optional<std::string>& by = std::nullopt);
// The `runs` table as CSV, ordered by run_id, for pandas, R and the plots.
void WriteRunsCsv(const std::filesystem::path& out_dir, const std::filesystem::path& file);
void WriteReportCsv(const std::filesystem::path& file, const CampaignReport& report);
void PrintReport(std::ostream& out, const CampaignReport& report);

}  // namespace tandem::campaign
