#include "sim/cosim_loop.h"

#include <iostream>
#include <limits>
#include <optional>

#include "sim/interrupt.h"
#include "sim/progress.h"
#include "sim/stream_lines.h"

namespace tandem::sim {
namespace {

std::vector<network::NodePosition> NodePositions(const std::vector<VehicleObservation>& observed,
                                                 const std::vector<network::NodePosition>& base_stations) {
  std::vector<network::NodePosition> positions;
  positions.reserve(observed.size() + base_stations.size());
  for (const VehicleObservation& o : observed) positions.push_back({o.x_m, o.y_m});
  positions.insert(positions.end(), base_stations.begin(), base_stations.end());
  return positions;
}

}  // namespace

void RunLoop(LoopParts parts, int steps, const std::string& progress_label, bool show_progress) {
  ProgressBar progress(progress_label, steps, show_progress);
  // SUMO (libsumo, in this process) prints its warnings to std::cerr: they
  // go above the bar, never into it.
  std::optional<StreamLines> above_bar;
  if (show_progress) above_bar.emplace(std::cerr, [&](const std::string& line) { progress.PrintAbove(line); });
  for (int k = 0; k < steps; ++k) {
    const double state_time_s = parts.plant.state_time_s();
    const std::vector<VehicleObservation> observed = parts.plant.Observe();
    parts.recorder.NoteContacts(k, parts.plant.Contacts());

    double rpnc_ms = std::numeric_limits<double>::quiet_NaN();
    const std::vector<DelayPrediction>* predictions = nullptr;
    if (parts.network) {
      parts.network->Plan(k, NodePositions(observed, parts.base_station_positions));
      rpnc_ms = parts.network->step_stats().back().plan_ms;
      predictions = &parts.network->predictions();
    }
    const std::vector<VehicleCommand> commands = parts.controllers.Decide(k, observed, predictions);
    if (parts.network) parts.controllers.Receive(parts.network->Send(k, parts.controllers.Outbox()));

    std::vector<double> applied(commands.size());
    for (std::size_t i = 0; i < commands.size(); ++i) {
      applied[i] = parts.plant.Command(i, observed[i].speed_mps, commands[i].input_mps2);
      if (applied[i] != commands[i].input_mps2) parts.recorder.NoteSpeedClamp();
    }
    parts.recorder.Record(k, state_time_s, observed, commands, applied, rpnc_ms);
    parts.plant.Advance();
    progress.Update(k + 1);
    if (const auto signal = PendingInterrupt()) {
      throw Interrupted(*signal, "interrupted by " + SignalName(*signal) + " after step " + std::to_string(k));
    }
  }
  parts.recorder.NoteContacts(steps, parts.plant.Contacts());
}

}  // namespace tandem::sim
