#pragma once

#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include "campaign/campaign_file.h"
#include "campaign/run_process.h"

// Runs a campaign's runs, each in its own process, and records each one in
// the database as it ends (docs/campaigns.md). Work is handed out one run
// at a time, since runs differ in length: to local child processes, and
// under MPI to the other ranks as well.
namespace tandem::campaign {

struct CampaignOptions {
  std::filesystem::path out_dir;
  int jobs{1};         // local runs at once
  bool resume{false};  // continue the campaign already in out_dir
  bool force{false};   // replace what out_dir holds
  bool show_progress{true};
};

struct CampaignTally {
  int total{};            // runs in the campaign
  int recorded_before{};  // found in the database on --resume
  int ok{};
  int failed{};
  int crashed{};
  int not_run{};                      // left for --resume by an interruption
  std::optional<int> interrupted_by;  // the signal
  double wall_s{};
};

// Workers elsewhere (MPI ranks): the engine hands them run indices.
class WorkerPool {
 public:
  virtual ~WorkerPool() = default;
  // Takes in what workers sent: results of finished runs (index, outcome).
  virtual std::vector<std::pair<int, RunOutcome>> Pump() = 0;
  virtual std::optional<int> TakeIdle() = 0;
  virtual void Assign(int worker, int run_index) = 0;
  virtual int Busy() const = 0;
  virtual void StopAll() = 0;  // after the last result: workers exit
};

// The campaign folder's layout.
std::filesystem::path DatabaseFile(const std::filesystem::path& out_dir);
std::filesystem::path RunDir(const std::filesystem::path& out_dir, const RunSpec& run);
std::filesystem::path LogFile(const std::filesystem::path& out_dir, const RunSpec& run);

// Every run the database lacks. `pool` may be null (one machine).
CampaignTally RunCampaign(const Campaign& campaign, const CampaignOptions& options, WorkerPool* pool);

}  // namespace tandem::campaign
