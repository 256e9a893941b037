#include "campaign/run_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "sim/process/interrupt.h"

namespace tandem::campaign {

std::string RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kFailed: return "failed";
    case RunStatus::kCrashed: return "crashed";
    case RunStatus::kInterrupted: return "interrupted";
  }
  return "failed";
}

std::optional<RunStatus> ParseRunStatus(const std::string& name) {
  for (RunStatus status : {RunStatus::kOk, RunStatus::kFailed, RunStatus::kCrashed, RunStatus::kInterrupted}) {
    if (RunStatusName(status) == name) return status;
  }
  return std::nullopt;
}
namespace {

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return "";
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The run's own account of why it stopped: its last "tandem: " line.
std::string ReasonFromLog(const std::filesystem::path& log_file) {
  std::ifstream in(log_file);
  std::string line;
  std::string reason;
  while (std::getline(in, line)) {
    if (line.rfind("tandem: ", 0) == 0) reason = line.substr(8);
  }
  return reason;
}

}  // namespace

std::filesystem::path SelfExecutable() { return std::filesystem::read_symlink("/proc/self/exe"); }

std::string HostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "";
  return name;
}

std::vector<std::string> RunArguments(const Campaign& campaign, const Variant& variant, const RunSpec& run,
                                      const std::filesystem::path& run_dir) {
  std::vector<std::string> args = {"run", campaign.scenario_file.string(), "--method", run.method, "--seed",
                                   std::to_string(run.seed), "--plant", campaign.plant, "--out", run_dir.string(),
                                   "--force", "--quiet",
                                   // The campaign's workers share the cores already.
                                   "--threads", "1"};
  if (!campaign.render) args.push_back("--no-render");
  if (!campaign.check_sumo_network) args.push_back("--no-network-check");
  if (campaign.max_steps) {
    args.push_back("--max-steps");
    args.push_back(std::to_string(*campaign.max_steps));
  }
  for (const ScenarioOverride& change : variant.overrides) {
    args.push_back("--set");
    args.push_back(change.path + "=" + change.value);
  }
  return args;
}

RunProcess::RunProcess(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
                       std::filesystem::path run_dir, std::filesystem::path log_file)
    : run_dir_(std::move(run_dir)), log_file_(std::move(log_file)), start_(std::chrono::steady_clock::now()) {
  std::filesystem::create_directories(log_file_.parent_path());
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw RuntimeFailure(std::string("cannot start a run: fork failed (") + std::strerror(errno) + ")");
  if (pid_ > 0) return;
  // The child: die with the campaign, log to the file, become `tandem run`.
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(128 + SIGKILL);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::signal(SIGINT, SIG_DFL);
  ::signal(SIGTERM, SIG_DFL);
  const int log = ::open(log_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (log >= 0) {
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    ::close(log);
  }
  const int null_in = ::open("/dev/null", O_RDONLY);
  if (null_in >= 0) ::dup2(null_in, STDIN_FILENO);
  std::vector<std::string> words = arguments;
  words.insert(words.begin(), executable.string());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  ::execv(executable.c_str(), argv.data());
  ::_exit(127);
}

std::optional<RunOutcome> RunProcess::Poll() {
  int status = 0;
  const pid_t done = ::waitpid(pid_, &status, WNOHANG);
  if (done == 0) return std::nullopt;
  if (done < 0) {
    RunOutcome lost;
    lost.status = RunStatus::kCrashed;
    lost.reason = std::string("the run process was lost (") + std::strerror(errno) + ")";
    lost.exit_code = -1;
    return lost;
  }
  RunOutcome outcome = OutcomeOf(status);
  // A run stopped on the campaign's behalf did not fail: it has not run yet.
  if (signalled_ && outcome.status != RunStatus::kOk) outcome.status = RunStatus::kInterrupted;
  return outcome;
}

void RunProcess::Signal(int signal) {
  signalled_ = true;
  ::kill(pid_, signal);
}

RunOutcome RunProcess::OutcomeOf(int wait_status) const {
  RunOutcome outcome;
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  outcome.host = HostName();
  outcome.summary_json = ReadText(run_dir_ / "summary.json");
  if (WIFSIGNALED(wait_status)) {
    outcome.exit_code = 128 + WTERMSIG(wait_status);
    // Stopped by an interrupt before it could install its handlers.
    const bool asked_to_stop = WTERMSIG(wait_status) == SIGINT || WTERMSIG(wait_status) == SIGTERM;
    outcome.status = asked_to_stop ? RunStatus::kInterrupted : RunStatus::kCrashed;
    outcome.reason = "the run process died by " + sim::SignalName(WTERMSIG(wait_status));
    return outcome;
  }
  outcome.exit_code = WEXITSTATUS(wait_status);
  if (outcome.exit_code == 0) {
    outcome.status = outcome.summary_json.empty() ? RunStatus::kFailed : RunStatus::kOk;
    if (outcome.summary_json.empty()) outcome.reason = "the run wrote no summary.json";
    return outcome;
  }
  if (outcome.exit_code == 128 + SIGINT || outcome.exit_code == 128 + SIGTERM) {
    outcome.status = RunStatus::kInterrupted;
  } else if (outcome.exit_code == 127) {
    outcome.status = RunStatus::kFailed;
    outcome.reason = "cannot start the tandem executable";
    return outcome;
  } else {
    // Exit 1: SUMO died or failed (the run itself turned that into an exit
    // code); exit 2: input the campaign's checks could not foresee.
    outcome.status = RunStatus::kFailed;
  }
  outcome.reason = ReasonFromLog(log_file_);
  if (outcome.reason.empty()) outcome.reason = "exit code " + std::to_string(outcome.exit_code);
  // SUMO died inside the run's own simulation process (docs/reliability.md).
  if (outcome.reason.rfind("the simulation process died by", 0) == 0) outcome.status = RunStatus::kCrashed;
  return outcome;
}

RunOutcome RunToEnd(const std::filesystem::path& executable, const std::vector<std::string>& arguments,
                    const std::filesystem::path& run_dir, const std::filesystem::path& log_file) {
  RunProcess process(executable, arguments, run_dir, log_file);
  bool asked = false;
  while (true) {
    if (auto outcome = process.Poll()) return *outcome;
    if (sim::PendingInterrupt() && !asked) {
      process.Signal(SIGTERM);
      asked = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace tandem::campaign
