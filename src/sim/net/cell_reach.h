#pragma once

#include <vector>

#include "network/rpnc_config.h"
#include "scenario/scenario.h"

namespace tandem::sim {

// For each vehicle, in platoon order: the base stations (indices into
// `stations`) within CellRange of the stretch of its route it can reach in
// the run, from its start to where it gets by speeding up at
// control.input_bounds.max_mps2 throughout (docs/method.md 1.7). Only their
// links are built. Where the route's shape cannot be read from the SUMO
// network (or a looping route), every station is in reach.
std::vector<std::vector<int>> CellReach(const Scenario& scenario, const std::vector<network::NodePosition>& stations);

}  // namespace tandem::sim
