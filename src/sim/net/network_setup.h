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
};

// Throws InputError when the scenario has flows but no base station and no
// direct links, since no packet could move.
NetworkSetup BuildNetworkSetup(const Scenario& scenario);

}  // namespace tandem::sim
