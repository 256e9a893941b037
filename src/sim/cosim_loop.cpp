#include "sim/cosim_loop.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>

#include "sim/process/interrupt.h"
#include "sim/process/progress.h"
#include "sim/process/stream_lines.h"

namespace tandem::sim {
namespace {

// 1e-6 m/s^2 over a step is a speed below zero of about 1e-7 m/s.
constexpr double kClampToleranceMps2 = 1e-6;

// Adds the wall time since the last lap to a phase's total.
class PhaseClock {
 public:
  void Lap(double& total_ms) {
    const auto now = std::chrono::steady_clock::now();
    total_ms += std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_{std::chrono::steady_clock::now()};
};

}  // namespace

void RunLoop(LoopParts parts, int steps, const std::string& progress_label, bool show_progress) {
  ProgressBar progress(progress_label, steps, show_progress);
  // SUMO (libsumo, in this process) prints its warnings to std::cerr: they
  // go above the bar, never into it.
  std::optional<StreamLines> above_bar;
  if (show_progress) above_bar.emplace(std::cerr, [&](const std::string& line) { progress.PrintAbove(line); });
  RunSummary::PhaseTotals& phases = parts.recorder.phases();
  for (int k = 0; k < steps; ++k) {
    PhaseClock clock;
    const double state_time_s = parts.plant.state_time_s();
    const std::vector<VehicleObservation> observed = parts.plant.Observe();
    parts.recorder.NoteContacts(k, parts.plant.Contacts());
    clock.Lap(phases.observe_ms);

    parts.network.Plan(k, observed);
    clock.Lap(phases.plan_ms);
    const std::vector<VehicleCommand> commands = parts.controllers.Decide(k, observed, parts.network);
    clock.Lap(phases.decide_ms);
    parts.controllers.Receive(parts.network.Send(k, parts.controllers.Sent()));
    clock.Lap(phases.send_ms);

    std::vector<double> applied(commands.size());
    for (std::size_t i = 0; i < commands.size(); ++i) {
      applied[i] = parts.plant.Command(i, observed[i].speed_mps, commands[i].input_mps2);
      // A QP's speed row holds to its solver's tolerance: a command that
      // undershoots zero speed by round-off is not a clamp worth a warning.
      if (std::abs(applied[i] - commands[i].input_mps2) > kClampToleranceMps2) parts.recorder.NoteSpeedClamp();
    }
    parts.recorder.Record(k, state_time_s, observed, commands, applied, parts.network.plan_ms());
    clock.Lap(phases.record_ms);
    parts.plant.Advance();
    clock.Lap(phases.advance_ms);
    progress.Update(k + 1);
    if (!parts.recorder.NoteEvents(k + 1, parts.plant.TakeEvents())) {
      // A member's route ended: the run ends with it, complete.
      parts.recorder.NoteContacts(k + 1, parts.plant.Contacts());
      return;
    }
    if (const auto signal = PendingInterrupt()) {
      throw Interrupted(*signal, "interrupted by " + SignalName(*signal) + " after step " + std::to_string(k));
    }
  }
  parts.recorder.NoteContacts(steps, parts.plant.Contacts());
}

}  // namespace tandem::sim
