#pragma once

#include <optional>
#include <string>

#include "core/errors.h"

namespace tandem::sim {

// SIGINT and SIGTERM ask the loop to stop after the step under way, so
// that SUMO closes (fcd.xml stays well-formed) and summary.json is written
// (docs/reliability.md). The signal is kept in a process-wide flag: a signal
// handler can reach nothing else.
void InstallInterruptHandlers();
// For the simulation process: SIGINT and SIGTERM stay blocked and are
// polled between steps. libsumo swaps in its own SIGINT handler while it
// works, and a signal it caught would be lost to Tandem; a blocked one waits.
void HoldInterrupts();
// Back to the default: SIGINT and SIGTERM end the process (after a run, for
// rendering, which has no step to finish).
void RestoreDefaultInterruptHandlers();
std::optional<int> PendingInterrupt();

// Thrown by the loop once an interrupt is pending; the command line exits
// with 128 + the signal (130 for SIGINT, 143 for SIGTERM).
class Interrupted : public RuntimeFailure {
 public:
  Interrupted(int signal, const std::string& what) : RuntimeFailure(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

std::string SignalName(int signal);

}  // namespace tandem::sim
