#include "campaign/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>

#include "campaign/engine.h"
#include "campaign/results_db.h"
#include "control/method.h"
#include "core/csv_writer.h"
#include "core/errors.h"
#include "core/rng.h"
#include "core/stats.h"

namespace tandem::campaign {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

double Number(const Cell& cell) {
  if (const auto* real = std::get_if<double>(&cell)) return *real;
  if (const auto* integer = std::get_if<std::int64_t>(&cell)) return static_cast<double>(*integer);
  return kNan;
}

std::string Text(const Cell& cell) {
  if (const auto* text = std::get_if<std::string>(&cell)) return *text;
  if (const auto* integer = std::get_if<std::int64_t>(&cell)) return std::to_string(*integer);
  if (const auto* real = std::get_if<double>(&cell)) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", *real);
    return buffer;
  }
  return "";
}

struct Run {
  std::string variant;
  std::int64_t seed{};
  std::string method;
  std::string status;
  double total{kNan};
  double state{kNan};
  int collisions{};
  int fallbacks{};
};

std::vector<Run> ReadRuns(ResultsDb& db) {
  std::vector<Run> runs;
  for (const Row& row : db.Query("SELECT variant, seed, method, status, total_cost, state_cost_total, collisions, "
                                 "fallbacks FROM runs ORDER BY run_id")) {
    Run run;
    run.variant = Text(row[0]);
    run.seed = static_cast<std::int64_t>(Number(row[1]));
    run.method = Text(row[2]);
    run.status = Text(row[3]);
    run.total = Number(row[4]);
    run.state = Number(row[5]);
    run.collisions = std::isnan(Number(row[6])) ? 0 : static_cast<int>(Number(row[6]));
    run.fallbacks = std::isnan(Number(row[7])) ? 0 : static_cast<int>(Number(row[7]));
    runs.push_back(run);
  }
  return runs;
}

const Run* Find(const std::vector<Run>& runs, const std::string& variant, std::int64_t seed,
                const std::string& method) {
  for (const Run& run : runs) {
    if (run.variant == variant && run.seed == seed && run.method == method &&
        run.status == RunStatusName(RunStatus::kOk))
      return &run;
  }
  return nullptr;
}

// The methods that ran, in Tandem's order of methods (control/method.h),
// whatever order their runs finished in.
std::vector<std::string> CampaignMethods(ResultsDb& db) {
  std::set<std::string> ran;
  for (const Row& row : db.Query("SELECT DISTINCT method FROM runs")) ran.insert(Text(row[0]));
  std::vector<std::string> methods;
  for (const std::string& method : control::MethodNames()) {
    if (ran.erase(method)) methods.push_back(method);
  }
  methods.insert(methods.end(), ran.begin(), ran.end());
  return methods;
}

std::string Show(const Estimate& estimate) {
  if (estimate.samples == 0) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.3f [%.3f, %.3f]", estimate.median, estimate.low, estimate.high);
  return buffer;
}

void AddEstimate(CsvWriter::Row& row, const Estimate& estimate) {
  if (estimate.samples == 0) {
    row.AddEmpty().AddEmpty().AddEmpty();
    return;
  }
  row.Add(estimate.median).Add(estimate.low).Add(estimate.high);
}

}  // namespace

Estimate Bootstrap(const std::vector<double>& values) {
  Estimate estimate;
  estimate.samples = static_cast<int>(values.size());
  if (values.empty()) return {kNan, kNan, kNan, 0};
  estimate.median = Median(values);
  Rng rng(kBootstrapSeed, static_cast<std::uint64_t>(RngStream::kBootstrap));
  std::vector<double> medians;
  medians.reserve(kBootstrapResamples);
  std::vector<double> resample(values.size());
  for (int b = 0; b < kBootstrapResamples; ++b) {
    for (double& value : resample) {
      const auto pick = static_cast<std::size_t>(rng.Uniform() * static_cast<double>(values.size()));
      value = values[std::min(pick, values.size() - 1)];
    }
    medians.push_back(Median(resample));
  }
  estimate.low = Quantile(medians, 0.025);
  estimate.high = Quantile(medians, 0.975);
  return estimate;
}

namespace {

// One method's statistics over the runs of `variants`, each run against the
// baselines of its own variant and seed.
ReportRow Summarise(const std::vector<Run>& runs, const std::set<std::string>& variants, const std::string& method) {
  ReportRow row;
  row.method = method;
  std::vector<double> total, state, ratio, state_ratio, latest_ratio, gap;
  for (const Run& run : runs) {
    if (!variants.count(run.variant) || run.method != method) continue;
    ++row.runs;
    if (run.status != RunStatusName(RunStatus::kOk)) continue;
    ++row.ok;
    row.collisions += run.collisions;
    row.fallbacks += run.fallbacks;
    total.push_back(run.total);
    state.push_back(run.state);
    const Run* worst = Find(runs, run.variant, run.seed, "worst-case");
    if (worst && worst->total > 0) ratio.push_back(run.total / worst->total);
    if (worst && worst->state > 0) state_ratio.push_back(run.state / worst->state);
    const Run* latest = Find(runs, run.variant, run.seed, "latest");
    if (latest && latest->total > 0) latest_ratio.push_back(run.total / latest->total);
    const Run* ideal = Find(runs, run.variant, run.seed, "zero-delay");
    if (worst && ideal && std::abs(worst->total - ideal->total) > 1e-12) {
      gap.push_back((worst->total - run.total) / (worst->total - ideal->total));
    }
  }
  if (total.size() >= 2) {
    const auto [lo, hi] = std::minmax_element(total.begin(), total.end());
    row.seeds_identical = *hi - *lo <= 1e-12 * std::max(1.0, std::abs(*hi));
  }
  row.total = Bootstrap(total);
  row.state_total = Bootstrap(state);
  row.ratio = Bootstrap(ratio);
  row.state_ratio = Bootstrap(state_ratio);
  row.latest_ratio = Bootstrap(latest_ratio);
  row.gap_closed = Bootstrap(gap);
  return row;
}

}  // namespace

CampaignReport BuildReport(const std::filesystem::path& out_dir, const std::optional<std::string>& by) {
  const std::filesystem::path file = DatabaseFile(out_dir);
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(out_dir.string() + ": no campaign.sqlite; expected a folder that tandem campaign wrote");
  }
  ResultsDb db(file);
  CampaignReport report;
  const auto name = db.Query("SELECT value FROM campaign WHERE key='name'");
  report.name = name.empty() ? "" : Text(name.front().front());
  const std::vector<std::string> columns = db.ColumnNames("variants");
  const std::vector<std::string> paths(columns.begin() + 2, columns.end());
  const auto by_column = by ? std::find(paths.begin(), paths.end(), *by) : paths.end();
  if (by && by_column == paths.end()) {
    std::string known;
    for (const std::string& path : paths) known += (known.empty() ? "" : ", ") + path;
    throw InputError("campaign report --by: '" + *by + "' is not a grid path of " + out_dir.string() +
                     "; expected one of: " + (known.empty() ? "(none: the campaign has no grid)" : known));
  }
  const std::vector<Run> runs = ReadRuns(db);
  const std::vector<std::string> methods = CampaignMethods(db);
  // The groups of variants a row pools: each variant alone, or (--by) every
  // variant with one value of that path, then all of them.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;  // label, grid values
  std::vector<std::set<std::string>> members;
  std::set<std::string> all;
  for (const Row& variant_row : db.Query("SELECT * FROM variants ORDER BY variant")) {
    const std::string variant = Text(variant_row[0]);
    all.insert(variant);
    std::vector<std::string> values;
    for (std::size_t i = 2; i < variant_row.size(); ++i) values.push_back(Text(variant_row[i]));
    if (!by) {
      groups.push_back({variant, values});
      members.push_back({variant});
      continue;
    }
    const std::string value = values[static_cast<std::size_t>(by_column - paths.begin())];
    const auto known = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.second[0] == value; });
    if (known == groups.end()) {
      groups.push_back({"pooled", {value}});
      members.push_back({variant});
    } else {
      members[static_cast<std::size_t>(known - groups.begin())].insert(variant);
    }
  }
  report.grid_paths = by ? std::vector<std::string>{*by} : paths;
  if (by) {
    groups.push_back({"all", {"all"}});
    members.push_back(all);
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (const std::string& method : methods) {
      ReportRow row = Summarise(runs, members[g], method);
      if (row.runs == 0) continue;
      row.variant = groups[g].first;
      row.grid_values = groups[g].second;
      report.rows.push_back(row);
    }
  }
  return report;
}

void WriteRunsCsv(const std::filesystem::path& out_dir, const std::filesystem::path& file) {
  ResultsDb db(DatabaseFile(out_dir));
  CsvWriter csv(file, db.ColumnNames("runs"));
  for (const Row& row : db.Query("SELECT * FROM runs ORDER BY run_id")) {
    CsvWriter::Row line;
    for (const Cell& cell : row) {
      if (const auto* integer = std::get_if<std::int64_t>(&cell)) {
        line.Add(static_cast<long>(*integer));
      } else if (const auto* real = std::get_if<double>(&cell)) {
        line.Add(*real);
      } else if (const auto* text = std::get_if<std::string>(&cell)) {
        line.Add(*text);
      } else {
        line.AddEmpty();
      }
    }
    csv.Write(line);
  }
}

void WriteReportCsv(const std::filesystem::path& file, const CampaignReport& report) {
  std::vector<std::string> header = {"variant"};
  header.insert(header.end(), report.grid_paths.begin(), report.grid_paths.end());
  for (const char* column : {"method", "runs", "ok"}) header.emplace_back(column);
  for (const char* measure :
       {"total", "state_total", "ratio_to_worst_case", "state_ratio_to_worst_case", "ratio_to_latest", "gap_closed"}) {
    for (const char* part : {"_median", "_ci_low", "_ci_high"}) header.push_back(std::string(measure) + part);
  }
  header.emplace_back("collisions");
  header.emplace_back("fallbacks");
  header.emplace_back("seeds_identical");
  CsvWriter csv(file, header);
  for (const ReportRow& row : report.rows) {
    CsvWriter::Row line;
    line.Add(row.variant);
    for (const std::string& value : row.grid_values) line.Add(value);
    line.Add(row.method).Add(row.runs).Add(row.ok);
    for (const Estimate* estimate :
         {&row.total, &row.state_total, &row.ratio, &row.state_ratio, &row.latest_ratio, &row.gap_closed}) {
      AddEstimate(line, *estimate);
    }
    line.Add(row.collisions).Add(row.fallbacks).Add(row.seeds_identical ? 1 : 0);
    csv.Write(line);
  }
}

void PrintReport(std::ostream& out, const CampaignReport& report) {
  out << "campaign " << report.name << ": medians over seeds [95 % bootstrap interval]\n";
  std::string last_variant;
  for (const ReportRow& row : report.rows) {
    if (row.variant != last_variant) {
      out << "\n" << row.variant;
      for (std::size_t i = 0; i < report.grid_paths.size(); ++i) {
        out << (i ? ", " : ": ") << report.grid_paths[i] << "=" << row.grid_values[i];
      }
      out << "\n";
      char head[256];
      std::snprintf(head, sizeof head, "  %-12s %6s  %-30s %-30s %-26s %-26s %-26s %-26s %s\n", "method", "ok", "total",
                    "state-only total", "/ worst-case", "state / worst-case", "/ latest", "gap closed", "coll.");
      out << head;
      last_variant = row.variant;
    }
    char line[384];
    std::snprintf(line, sizeof line, "  %-12s %3d/%-3d %-30s %-30s %-26s %-26s %-26s %-26s %d\n", row.method.c_str(),
                  row.ok, row.runs, Show(row.total).c_str(), Show(row.state_total).c_str(), Show(row.ratio).c_str(),
                  Show(row.state_ratio).c_str(), Show(row.latest_ratio).c_str(), Show(row.gap_closed).c_str(),
                  row.collisions);
    out << line;
  }
  std::string same;
  for (const ReportRow& row : report.rows) {
    if (row.seeds_identical) same += (same.empty() ? "" : ", ") + row.method + " (" + row.variant + ")";
  }
  if (!same.empty()) {
    out << "\nnote: every seed gave the same total for " << same
        << ": the seeds make no difference there, and their intervals have no width\n";
  }
}

}  // namespace tandem::campaign
