#pragma once

#include <filesystem>

#include "scenario/scenario.h"

namespace tandem {

struct ScenarioLoadOptions {
  // Check the scenario against its SUMO network: the network reads, its
  // lanes have positive lengths, the route exists, connects and fits the
  // run, lanes, positions and speeds fit the route (docs/reliability.md).
  // Off only with `--no-network-check`, for a network the check misreads.
  bool check_sumo_network{true};
};

// Parses and validates a scenario file (schema: docs/scenario.md). Throws
// InputError naming the file, the line, the field, the bad value and what was
// expected. Relative paths inside the file are resolved against its folder.
Scenario LoadScenario(const std::filesystem::path& file, const ScenarioLoadOptions& options = {});

// The vehicle ids of all platoons, in platoon order.
std::vector<std::string> VehicleIds(const Scenario& scenario);

}  // namespace tandem
