#include "sim/process/child_process.h"

#include <sys/prctl.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "core/errors.h"
#include "sim/process/interrupt.h"

namespace tandem::sim {
namespace {

volatile pid_t child_pid = 0;

extern "C" void ForwardToChild(int signal) {
  if (child_pid > 0) ::kill(child_pid, signal);
}

}  // namespace

ChildOutcome RunInChild(const std::function<int()>& body) {
  std::cout.flush();
  std::fflush(nullptr);
  // SIGINT and SIGTERM stay blocked across the fork until each side has its
  // handler, so that none is lost in between: the parent's passes them on.
  sigset_t interrupts, previous;
  sigemptyset(&interrupts);
  sigaddset(&interrupts, SIGINT);
  sigaddset(&interrupts, SIGTERM);
  sigprocmask(SIG_BLOCK, &interrupts, &previous);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    sigprocmask(SIG_SETMASK, &previous, nullptr);
    throw RuntimeFailure("cannot start the simulation process (fork failed)");
  }
  // Both sides hear SIGINT and SIGTERM afterwards, whatever the mask was.
  sigdelset(&previous, SIGINT);
  sigdelset(&previous, SIGTERM);
  if (pid == 0) {
    // No orphans: the simulation dies with the command that started it, and
    // with it the run folder's lock (docs/reliability.md).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(128 + SIGKILL);
    InstallInterruptHandlers();
    sigprocmask(SIG_SETMASK, &previous, nullptr);
    HoldInterrupts();
    const int code = body();
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    ::_exit(code);
  }
  child_pid = pid;
  struct sigaction forward {};
  forward.sa_handler = ForwardToChild;
  sigemptyset(&forward.sa_mask);
  struct sigaction old_int {
  }, old_term{};
  sigaction(SIGINT, &forward, &old_int);
  sigaction(SIGTERM, &forward, &old_term);
  sigprocmask(SIG_SETMASK, &previous, nullptr);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  child_pid = 0;
  ChildOutcome outcome;
  if (WIFSIGNALED(status)) {
    outcome.killed = true;
    outcome.signal = WTERMSIG(status);
  } else {
    outcome.exit_code = WEXITSTATUS(status);
  }
  return outcome;
}

}  // namespace tandem::sim
