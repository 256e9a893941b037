#include "campaign/engine.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <iostream>
#include <memory>
#include <thread>

#include "campaign/results_db.h"
#include "campaign/run_table.h"
#include "core/errors.h"
#include "sim/process/interrupt.h"
#include "sim/process/progress.h"
#include "sim/process/run_folder.h"

namespace tandem::campaign {
namespace {

// One campaign per folder at a time: a second one would interleave rows.
constexpr const char* kCampaignLockFile = ".tandem-campaign.lock";

class FolderLock {
 public:
  explicit FolderLock(const std::filesystem::path& out_dir) {
    const std::filesystem::path file = out_dir / kCampaignLockFile;
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(file.string() + ": cannot create the campaign's lock file");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError(out_dir.string() + ": another campaign is running in this folder; expected a free folder");
    }
  }
  ~FolderLock() { ::close(fd_); }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_{-1};
};

void PrepareFolder(const Campaign& campaign, const CampaignOptions& options) {
  const std::filesystem::path db = DatabaseFile(options.out_dir);
  std::filesystem::create_directories(options.out_dir);
  if (options.force) {
    // It deletes its own names only, and never in a folder that is not its to take.
    if (const auto why = sim::ForceRefusal(options.out_dir, {campaign.file, campaign.scenario_file})) {
      throw InputError(options.out_dir.string() + ": refused even with --force, since " + *why +
                       "; expected a folder for the campaign");
    }
    for (const char* name : {"campaign.sqlite", "campaign.sqlite-wal", "campaign.sqlite-shm", "report.csv"}) {
      std::filesystem::remove(options.out_dir / name);
    }
    for (const char* name : {"runs", "logs", "plots"}) std::filesystem::remove_all(options.out_dir / name);
    return;
  }
  if (std::filesystem::exists(db) && !options.resume) {
    throw InputError(options.out_dir.string() + ": holds a campaign already (campaign.sqlite); expected --resume " +
                     "to continue it, --force to start again, or another --out");
  }
  if (!std::filesystem::exists(db)) {
    // A folder without a campaign: it must be empty, or the campaign would write over the user's files.
    std::vector<std::string> foreign;
    for (const auto& entry : std::filesystem::directory_iterator(options.out_dir)) {
      const std::string name = entry.path().filename().string();
      if (name != kCampaignLockFile) foreign.push_back(name);
    }
    if (!foreign.empty()) {
      throw InputError(options.out_dir.string() + ": the folder holds files that no tandem campaign wrote (" +
                       foreign.front() + (foreign.size() > 1 ? ", ..." : "") +
                       "); expected an empty folder, a campaign to --resume, or --force");
    }
  }
}

struct Local {
  int index;
  std::unique_ptr<RunProcess> process;
};

class Recorder {
 public:
  Recorder(ResultsDb& db, const CampaignTables& tables, const std::vector<Variant>& variants,
           const std::vector<RunSpec>& runs, CampaignTally& tally)
      : db_(db), tables_(tables), variants_(variants), runs_(runs), tally_(tally) {}

  void Record(int index, const RunOutcome& outcome) {
    if (outcome.status == RunStatus::kInterrupted) {
      ++tally_.not_run;
      return;
    }
    const RunSpec& run = runs_[static_cast<std::size_t>(index)];
    const std::string dir = "runs/" + run.run_id;
    db_.Insert("runs", tables_.run_columns,
               RunRow(tables_, variants_[static_cast<std::size_t>(run.variant)], run, outcome, dir));
    if (outcome.status == RunStatus::kOk) ++tally_.ok;
    if (outcome.status == RunStatus::kFailed) ++tally_.failed;
    if (outcome.status == RunStatus::kCrashed) ++tally_.crashed;
    if (outcome.status != RunStatus::kOk) {
      failures_.push_back(run.run_id + ": " + RunStatusName(outcome.status) + ": " + outcome.reason);
    }
  }
  const std::vector<std::string>& failures() const { return failures_; }

 private:
  ResultsDb& db_;
  const CampaignTables& tables_;
  const std::vector<Variant>& variants_;
  const std::vector<RunSpec>& runs_;
  CampaignTally& tally_;
  std::vector<std::string> failures_;
};

}  // namespace

std::filesystem::path DatabaseFile(const std::filesystem::path& out_dir) { return out_dir / "campaign.sqlite"; }

std::filesystem::path RunDir(const std::filesystem::path& out_dir, const RunSpec& run) {
  return out_dir / "runs" / run.run_id;
}

std::filesystem::path LogFile(const std::filesystem::path& out_dir, const RunSpec& run) {
  return out_dir / "logs" / (run.run_id + ".log");
}

CampaignTally RunCampaign(const Campaign& campaign, const CampaignOptions& options, WorkerPool* pool) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(options.out_dir);
  const FolderLock lock(options.out_dir);
  PrepareFolder(campaign, options);
  const std::vector<Variant> variants = ExpandVariants(campaign);
  const std::vector<RunSpec> runs = ExpandRuns(campaign, variants);
  ResultsDb db(DatabaseFile(options.out_dir));
  // Runs read these files as they start: one changed mid-campaign stops it
  // before any result of the changed files is recorded (docs/reliability.md).
  const std::vector<std::filesystem::path> input_files = InputFiles(campaign, variants);
  const std::string inputs = InputsFingerprint(input_files);
  const CampaignTables tables = PrepareTables(db, campaign, variants, runs, inputs);
  if (options.resume) {
    const std::vector<std::string> again = ForgetRunsFailedFromOutside(db);
    if (!again.empty()) {
      std::cerr << "tandem: resume: running " << again.size() << " run" << (again.size() == 1 ? "" : "s")
                << " again that failed for a reason outside the run (" << again.front()
                << (again.size() > 1 ? ", ..." : "") << ")\n";
    }
  }
  const std::set<std::string> recorded = RecordedRunIds(db);

  CampaignTally tally;
  tally.total = static_cast<int>(runs.size());
  std::deque<int> pending;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (recorded.count(runs[i].run_id)) {
      ++tally.recorded_before;
    } else {
      pending.push_back(static_cast<int>(i));
    }
  }
  Recorder recorder(db, tables, variants, runs, tally);
  const std::filesystem::path executable = SelfExecutable();
  std::vector<Local> local;
  sim::ProgressBar progress("campaign " + campaign.name, static_cast<long>(pending.size()), options.show_progress);
  const std::size_t to_run = pending.size();
  auto start_run = [&](int index) {
    const RunSpec& run = runs[static_cast<std::size_t>(index)];
    const auto args =
        RunArguments(campaign, variants[static_cast<std::size_t>(run.variant)], run, RunDir(options.out_dir, run));
    local.push_back({index, std::make_unique<RunProcess>(executable, args, RunDir(options.out_dir, run),
                                                         LogFile(options.out_dir, run))});
  };
  std::size_t finished = 0;
  bool inputs_changed = false;
  auto check_inputs = [&] {
    if (inputs_changed || InputsFingerprint(input_files) == inputs) return !inputs_changed;
    inputs_changed = true;
    tally.not_run += static_cast<int>(pending.size());
    pending.clear();
    for (Local& run : local) run.process->Signal(SIGTERM);
    return false;
  };
  auto record = [&](int index, const RunOutcome& outcome) {
    if (check_inputs()) {
      recorder.Record(index, outcome);
    } else {
      ++tally.not_run;
    }
  };
  while (!pending.empty() || !local.empty() || (pool && pool->Busy() > 0)) {
    if (!tally.interrupted_by) {
      if (const auto signal = sim::PendingInterrupt()) {
        tally.interrupted_by = *signal;
        tally.not_run += static_cast<int>(pending.size());
        pending.clear();
        for (Local& run : local) run.process->Signal(SIGTERM);
      }
    }
    while (static_cast<int>(local.size()) < options.jobs && !pending.empty() && check_inputs()) {
      start_run(pending.front());
      pending.pop_front();
    }
    bool progressed = false;
    if (pool) {
      for (const auto& [index, outcome] : pool->Pump()) {
        record(index, outcome);
        ++finished;
        progressed = true;
      }
      while (!pending.empty() && check_inputs()) {
        const auto worker = pool->TakeIdle();
        if (!worker) break;
        pool->Assign(*worker, pending.front());
        pending.pop_front();
      }
    }
    for (auto it = local.begin(); it != local.end();) {
      if (auto outcome = it->process->Poll()) {
        record(it->index, *outcome);
        ++finished;
        progressed = true;
        it = local.erase(it);
      } else {
        ++it;
      }
    }
    if (progressed) progress.Update(static_cast<long>(finished));
    if (!progressed) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (pool) pool->StopAll();
  progress.Update(static_cast<long>(to_run));
  tally.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& failure : recorder.failures()) std::cerr << "tandem: campaign run " << failure << '\n';
  if (inputs_changed) {
    throw InputError("the campaign's scenario, network or another input file changed while it ran; it stopped, and " +
                     std::to_string(tally.not_run) + " runs were not recorded (the rows before the change are in " +
                     DatabaseFile(options.out_dir).string() +
                     "); restore the files to --resume, or start again with --force");
  }
  return tally;
}

}  // namespace tandem::campaign
