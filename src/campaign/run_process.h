#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "campaign/campaign_file.h"

// One campaign run as its own process: `tandem run` with the variant's
// `--set` values, into the run's folder. libsumo holds global state, so a
// process is the unit of parallel work (docs/campaigns.md).
namespace tandem::campaign {

// How a run ended. An interrupted run is not recorded: --resume runs it again.
enum class RunStatus { kOk, kFailed, kCrashed, kInterrupted };
// "ok", "failed", "crashed", "interrupted": as the runs table stores it.
std::string RunStatusName(RunStatus status);
std::optional<RunStatus> ParseRunStatus(const std::string& name);

// How one run ended, as the campaign records it.
struct RunOutcome {
  RunStatus status{RunStatus::kFailed};
  std::string reason;        // empty when ok
  int exit_code{0};          // the process's, or 128 + the signal that killed it
  std::string summary_json;  // the run's summary.json, when it wrote one
  double wall_s{};
  std::string host;
};

// The command line of one run, after the executable.
std::vector<std::string> RunArguments(const Campaign& campaign, const Variant& variant, const RunSpec& run,
                                      const std::filesystem::path& run_dir);

// The executable to start runs with: this one.
std::filesystem::path SelfExecutable();

class RunProcess {
 public:
  // Starts the run; its stdout and stderr go to `log_file`. The child dies
  // with this process (PR_SET_PDEATHSIG), so a killed campaign leaves no
  // run behind to race a resumed one.
  RunProcess(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
             std::filesystem::path run_dir, std::filesystem::path log_file);
  RunProcess(const RunProcess&) = delete;
  RunProcess& operator=(const RunProcess&) = delete;

  // The outcome once the process has ended; nothing while it runs.
  std::optional<RunOutcome> Poll();
  // Asks the run to stop (the campaign is being interrupted): whatever it
  // then ends with, short of ok, is "interrupted" and left for --resume.
  void Signal(int signal);

 private:
  RunOutcome OutcomeOf(int wait_status) const;

  pid_t pid_{-1};
  bool signalled_{false};
  std::filesystem::path run_dir_;
  std::filesystem::path log_file_;
  std::chrono::steady_clock::time_point start_;
};

// Runs one run to its end in this process's child (an MPI worker's way).
RunOutcome RunToEnd(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
                    const std::filesystem::path& run_dir, const std::filesystem::path& log_file);

std::string HostName();

}  // namespace tandem::campaign
