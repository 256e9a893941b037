#include "sim/process/interrupt.h"

#include <csignal>
#include <ctime>

namespace tandem::sim {
namespace {

volatile std::sig_atomic_t pending_signal = 0;

extern "C" void OnInterrupt(int signal) { pending_signal = signal; }

sigset_t Interrupts() {
  sigset_t interrupts;
  sigemptyset(&interrupts);
  sigaddset(&interrupts, SIGINT);
  sigaddset(&interrupts, SIGTERM);
  return interrupts;
}

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A parent may hand them down blocked (seen under ctest): a run must hear them.
  const sigset_t interrupts = Interrupts();
  sigprocmask(SIG_UNBLOCK, &interrupts, nullptr);
}

void HoldInterrupts() {
  const sigset_t interrupts = Interrupts();
  sigprocmask(SIG_BLOCK, &interrupts, nullptr);
}

void RestoreDefaultInterruptHandlers() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const sigset_t interrupts = Interrupts();
  sigprocmask(SIG_UNBLOCK, &interrupts, nullptr);
}

std::optional<int> PendingInterrupt() {
  if (pending_signal == 0) {
    // One that waits while held (HoldInterrupts): take it now.
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGINT) || sigismember(&pending, SIGTERM)) {
      const sigset_t interrupts = Interrupts();
      const timespec now{0, 0};
      const int signal = sigtimedwait(&interrupts, nullptr, &now);
      if (signal > 0) pending_signal = signal;
    }
  }
  if (pending_signal == 0) return std::nullopt;
  return static_cast<int>(pending_signal);
}

std::string SignalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGABRT: return "SIGABRT";
    case SIGSEGV: return "SIGSEGV";
    case SIGKILL: return "SIGKILL";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
  }
  return "signal " + std::to_string(signal);
}

}  // namespace tandem::sim
