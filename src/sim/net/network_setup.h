#pragma once

#include <string>
#include <vector>

#include "network/rpnc.h"
#include "network/topology.h"
#include "scenario/scenario.h"

namespace tandem::sim {

// The scenario's network section as the communication realm's types. Node
// order: every vehicle in platoon order, then the base stations.
struct NetworkSetup {
  network::Topology topology;
  network::RpncConfig config;
  std::vector<std::string> vehicle_ids;
  std::vector<network::NodePosition> base_station_positions;
  // Under network.cells (docs/method.md 1.7): per vehicle, the base stations
  // its radio links go to; empty otherwise (every vehicle to every station).
  std::vector<std::vector<int>> reach;
};

// Throws InputError when the scenario has flows but no base station and no
// direct links, since no packet could move.
NetworkSetup BuildNetworkSetup(const Scenario& scenario);

}  // namespace tandem::sim
