#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace tandem {

// One field of a scenario replaced: `path` is dotted (control.weights.input,
// platoons[0].lane), `value` is YAML text, and `origin` is what an error
// names instead of the file's line ("--set ...", "campaign.yaml:12").
struct ScenarioOverride {
  std::string path;
  std::string value;
  std::string origin;
};

// Parses `PATH=VALUE` as `--set` takes it; throws InputError otherwise.
ScenarioOverride ParseSetFlag(const std::string& text);

struct ScenarioLoadOptions {
  // Check the scenario against its SUMO network: the network reads, its
  // lanes have positive lengths, the route exists, connects and fits the
  // run, lanes, positions and speeds fit the route (docs/reliability.md).
  // Off only with `--no-network-check`, for a network the check misreads.
  bool check_sumo_network{true};
  // Values put in place of the file's before it is read, and validated as
  // if the file said them (`--set`, a campaign's grid): docs/scenario.md.
  std::vector<ScenarioOverride> overrides;
};

// Parses and validates a scenario file (schema: docs/scenario.md). Throws
// InputError naming the file, the line, the field, the bad value and what was
// expected. Relative paths inside the file are resolved against its folder.
Scenario LoadScenario(const std::filesystem::path& file, const ScenarioLoadOptions& options = {});

// The vehicle ids of all platoons, in platoon order.
std::vector<std::string> VehicleIds(const Scenario& scenario);

// How far from a base station its radio links reach under network.cells:
// range_m, or the path-loss curve's midpoint + 5 widths.
double CellRange(const NetworkConfig& network);

}  // namespace tandem
