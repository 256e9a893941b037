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
    for (const char* name :
         {"campaign.sqlite", "campaign.sqlite-wal", "campaign.sqlite-shm", "report.csv", "runs.csv", "index.html"}) {
      std::filesystem::remove(options.out_dir / name);
    }
    for (const char* name : {"runs", "logs", "plots", "pages"}) std::filesystem::remove_all(options.out_dir / name);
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
    InsertRun(db_, tables_, variants_[static_cast<std::size_t>(run.variant)], run, outcome, dir);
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

namespace {

// What --resume runs again, said once (run_table.h ForgetRunsFailedFromOutside).
void ForgetOutsideFailures(ResultsDb& db) {
  const std::vector<std::string> again = ForgetRunsFailedFromOutside(db);
  if (again.empty()) return;
  std::cerr << "tandem: resume: running " << again.size() << " run" << (again.size() == 1 ? "" : "s")
            << " again that failed for a reason outside the run (" << again.front() << (again.size() > 1 ? ", ..." : "")
            << ")\n";
}

// Hands the pending runs to local processes and MPI workers, and records
// each as it ends; stops handing out at an interrupt or a changed input file.
class Dispatcher {
 public:
  Dispatcher(const Campaign& campaign, const CampaignOptions& options, const std::vector<Variant>& variants,
             const std::vector<RunSpec>& runs, std::vector<std::filesystem::path> input_files, std::string inputs,
             Recorder& recorder, CampaignTally& tally, WorkerPool* pool)
      : campaign_(campaign),
        options_(options),
        variants_(variants),
        runs_(runs),
        input_files_(std::move(input_files)),
        inputs_(std::move(inputs)),
        recorder_(recorder),
        tally_(tally),
        pool_(pool),
        executable_(SelfExecutable()) {}

  void Add(int index) { pending_.push_back(index); }
  std::size_t pending() const { return pending_.size(); }
  bool inputs_changed() const { return inputs_changed_; }
  bool Busy() const { return !pending_.empty() || !local_.empty() || (pool_ && pool_->Busy() > 0); }

  // One round: start what may start, record what ended; how many ended.
  std::size_t Step() {
    if (!tally_.interrupted_by) {
      if (const auto signal = sim::PendingInterrupt()) {
        tally_.interrupted_by = *signal;
        StopHandingOut();
      }
    }
    while (static_cast<int>(local_.size()) < options_.jobs && !pending_.empty() && InputsUnchanged()) {
      Start(pending_.front());
      pending_.pop_front();
    }
    std::size_t ended = 0;
    if (pool_) {
      for (const auto& [index, outcome] : pool_->Pump()) {
        Record(index, outcome);
        ++ended;
      }
      while (!pending_.empty() && InputsUnchanged()) {
        const auto worker = pool_->TakeIdle();
        if (!worker) break;
        pool_->Assign(*worker, pending_.front());
        pending_.pop_front();
      }
    }
    for (auto it = local_.begin(); it != local_.end();) {
      if (auto outcome = it->process->Poll()) {
        Record(it->index, *outcome);
        ++ended;
        it = local_.erase(it);
      } else {
        ++it;
      }
    }
    return ended;
  }

 private:
  void Start(int index) {
    const RunSpec& run = runs_[static_cast<std::size_t>(index)];
    const auto args =
        RunArguments(campaign_, variants_[static_cast<std::size_t>(run.variant)], run, RunDir(options_.out_dir, run));
    local_.push_back({index, std::make_unique<RunProcess>(executable_, args, RunDir(options_.out_dir, run),
                                                          LogFile(options_.out_dir, run))});
  }

  void StopHandingOut() {
    tally_.not_run += static_cast<int>(pending_.size());
    pending_.clear();
    for (Local& run : local_) run.process->Signal(SIGTERM);
  }

  // Runs read the input files as they start: checked before each starts and
  // as each ends, a change stops the campaign before any row of it is kept.
  // The files are read again only when one's size or time moved, since with
  // MPI the check runs every round while runs wait for a worker.
  bool InputsUnchanged() {
    if (!inputs_changed_ && StampsMoved() && InputsFingerprint(input_files_) != inputs_) {
      inputs_changed_ = true;
      StopHandingOut();
    }
    return !inputs_changed_;
  }

  // Taken before the files are read, so that a change while they are read
  // moves the stamps again. None at first: the first check reads the files.
  bool StampsMoved() {
    std::vector<std::pair<std::uintmax_t, std::filesystem::file_time_type>> now;
    for (const auto& file : input_files_) {
      std::error_code error;
      const std::uintmax_t size = std::filesystem::file_size(file, error);
      now.emplace_back(error ? 0 : size, std::filesystem::last_write_time(file, error));
    }
    const bool moved = now != stamps_;
    stamps_ = std::move(now);
    return moved;
  }

  void Record(int index, const RunOutcome& outcome) {
    if (InputsUnchanged()) {
      recorder_.Record(index, outcome);
    } else {
      ++tally_.not_run;
    }
  }

  const Campaign& campaign_;
  const CampaignOptions& options_;
  const std::vector<Variant>& variants_;
  const std::vector<RunSpec>& runs_;
  std::vector<std::filesystem::path> input_files_;
  std::string inputs_;
  Recorder& recorder_;
  CampaignTally& tally_;
  WorkerPool* pool_;
  std::filesystem::path executable_;
  std::deque<int> pending_;
  std::vector<Local> local_;
  std::vector<std::pair<std::uintmax_t, std::filesystem::file_time_type>> stamps_;
  bool inputs_changed_{false};
};

}  // namespace

CampaignTally RunCampaign(const Campaign& campaign, const CampaignOptions& options, WorkerPool* pool) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(options.out_dir);
  const FolderLock lock(options.out_dir);
  PrepareFolder(campaign, options);
  const std::vector<Variant> variants = ExpandVariants(campaign);
  const std::vector<RunSpec> runs = ExpandRuns(campaign, variants);
  ResultsDb db(DatabaseFile(options.out_dir));
  std::vector<std::filesystem::path> input_files = InputFiles(campaign, variants);
  std::string inputs = InputsFingerprint(input_files);
  const CampaignTables tables = PrepareTables(db, campaign, variants, runs, inputs);
  if (options.resume) ForgetOutsideFailures(db);
  const std::set<std::string> recorded = RecordedRunIds(db);

  CampaignTally tally;
  tally.total = static_cast<int>(runs.size());
  Recorder recorder(db, tables, variants, runs, tally);
  Dispatcher dispatcher(campaign, options, variants, runs, std::move(input_files), std::move(inputs), recorder, tally,
                        pool);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (recorded.count(runs[i].run_id)) {
      ++tally.recorded_before;
    } else {
      dispatcher.Add(static_cast<int>(i));
    }
  }
  const std::size_t to_run = dispatcher.pending();
  sim::ProgressBar progress("campaign " + campaign.name, static_cast<long>(to_run), options.show_progress);
  std::size_t finished = 0;
  while (dispatcher.Busy()) {
    const std::size_t ended = dispatcher.Step();
    finished += ended;
    if (ended > 0) progress.Update(static_cast<long>(finished));
    if (ended == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (pool) pool->StopAll();
  progress.Update(static_cast<long>(to_run));
  tally.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& failure : recorder.failures()) std::cerr << "tandem: campaign run " << failure << '\n';
  if (dispatcher.inputs_changed()) {
    throw InputError("the campaign's scenario, network or another input file changed while it ran; it stopped, and " +
                     std::to_string(tally.not_run) + " runs were not recorded (the rows before the change are in " +
                     DatabaseFile(options.out_dir).string() +
                     "); restore the files to --resume, or start again with --force");
  }
  return tally;
}

}  // namespace tandem::campaign
