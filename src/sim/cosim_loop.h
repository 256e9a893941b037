#pragma once

#include <string>
#include <vector>

#include "network/rpnc.h"
#include "sim/controllers.h"
#include "sim/plant.h"
#include "sim/recorder.h"

namespace tandem::sim {

// The parts of one run. `network` is null where nothing crosses one.
struct LoopParts {
  Plant& plant;
  Controllers& controllers;
  network::RpncNetwork* network;
  Recorder& recorder;
  // Where the base stations stand: the network's nodes after the vehicles.
  std::vector<network::NodePosition> base_station_positions;
};

// The one co-simulation loop (docs/architecture.md), for steps 0..steps-1:
// read the plant, plan the network, run the controllers, hand their
// messages to the network and deliver its packets, apply the commands,
// record, advance the plant. A RuntimeFailure (SUMO, TraCI) propagates with
// every whole step already recorded.
void RunLoop(LoopParts parts, int steps, const std::string& progress_label, bool show_progress);

}  // namespace tandem::sim
