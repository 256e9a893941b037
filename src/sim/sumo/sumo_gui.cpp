#include "sim/sumo/sumo_gui.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "core/errors.h"
#include "sim/process/local_port.h"

namespace tandem::sim {
namespace {

constexpr const char* kGuiBinary = "sumo-gui";
constexpr auto kListenTimeout = std::chrono::seconds(60);
constexpr auto kQuitTimeout = std::chrono::seconds(10);

bool OnPath(const std::string& binary) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t begin = 0;
  while (begin <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(begin, end - begin)) / binary;
    if (access(candidate.c_str(), X_OK) == 0) return true;
    begin = end + 1;
  }
  return false;
}

// In the child, before exec: a clean signal state (the simulation process
// holds SIGINT and SIGTERM blocked and ignores SIGPIPE, and exec keeps
// both), death with Tandem, and SUMO's console output out of Tandem's
// (sumo.log has it).
[[noreturn]] void ExecGui(std::vector<std::string> args) {
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  std::signal(SIGPIPE, SIG_DFL);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  const int null = open("/dev/null", O_WRONLY);
  if (null >= 0) {
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
  }
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  execvp(argv.front(), argv.data());
  _exit(127);
}

}  // namespace

SumoGuiProcess::SumoGuiProcess(const std::vector<std::string>& sumo_arguments) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    throw InputError(
        "--gui needs a display, and DISPLAY is not set; on a machine without one, run it under "
        "Xvfb: xvfb-run -a tandem run --gui ...");
  }
  if (!OnPath(kGuiBinary)) {
    throw InputError(std::string("--gui needs ") + kGuiBinary + " on the PATH (Debian package sumo)");
  }
  port_ = FreeLocalPort();
  std::vector<std::string> args = {kGuiBinary};
  args.insert(args.end(), sumo_arguments.begin(), sumo_arguments.end());
  args.insert(args.end(), {"--remote-port", std::to_string(port_), "--start", "true", "--quit-on-end", "true",
                           "--window-size", "1280,720"});
  pid_ = fork();
  if (pid_ < 0) throw RuntimeFailure("cannot start sumo-gui (fork failed)");
  if (pid_ == 0) ExecGui(args);
  const auto deadline = std::chrono::steady_clock::now() + kListenTimeout;
  while (!PortIsListening(port_)) {
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      const std::string how = WIFEXITED(status) ? "with code " + std::to_string(WEXITSTATUS(status))
                                                : "by signal " + std::to_string(WTERMSIG(status));
      throw RuntimeFailure("sumo-gui ended " + how + " before it listened on port " + std::to_string(port_) +
                           " (see sumo.log in the run folder)");
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
      throw RuntimeFailure("sumo-gui did not listen on port " + std::to_string(port_) + " within 60 s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

SumoGuiProcess::~SumoGuiProcess() {
  if (pid_ <= 0) return;
  // With --quit-on-end it quits once the TraCI connection closes.
  const auto deadline = std::chrono::steady_clock::now() + kQuitTimeout;
  while (waitpid(pid_, nullptr, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace tandem::sim
