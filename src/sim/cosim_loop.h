#pragma once

#include <string>
#include <vector>

#include "sim/parts/controllers.h"
#include "sim/parts/network.h"
#include "sim/parts/plant.h"
#include "sim/record/recorder.h"

namespace tandem::sim {

// The parts of one run.
struct LoopParts {
  Plant& plant;
  Controllers& controllers;
  Network& network;
  Recorder& recorder;
};

// The one co-simulation loop (docs/architecture.md), for steps 0..steps-1:
// read the plant, plan the network, run the controllers, hand their
// messages to the network and deliver its packets, apply the commands,
// record, advance the plant. A RuntimeFailure (SUMO, TraCI) propagates with
// every whole step already recorded.
void RunLoop(LoopParts parts, int steps, const std::string& progress_label, bool show_progress);

}  // namespace tandem::sim
