#pragma once

#include <functional>

namespace tandem::sim {

// How a child ended: its exit code, or the signal that killed it.
struct ChildOutcome {
  bool killed{false};
  int exit_code{0};
  int signal{0};
};

// Runs `body` in a forked child process and waits for it. An abort inside
// SUMO cannot be caught in the process it happens in; in a child its death
// is seen by the parent, which can still write what the run needs
// (docs/reliability.md). SIGINT and SIGTERM sent to the parent are passed
// on to the child, which finishes its step and exits 130 or 143. Call it
// before anything has opened SUMO: libsumo's state must be the child's only.
ChildOutcome RunInChild(const std::function<int()>& body);

}  // namespace tandem::sim
