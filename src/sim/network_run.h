#pragma once

#include <filesystem>

#include "scenario/scenario.h"

namespace tandem::sim {

struct NetworkRunOptions {
  std::filesystem::path out_dir;
  bool show_progress{true};
};

struct NetworkRunResult {
  int steps{};
  double wall_s{};
  double on_time_fraction{};  // NaN when nothing was promised
  int promised{};
};

// `tandem network`: the communication realm alone, for the scenario's steps.
// Vehicles move in straight lines along x from their initial positions at
// their initial speeds (y = 0); base stations stand where the scenario puts
// them. Writes topology.json, packets.csv, hops.csv and summary.json.
NetworkRunResult RunNetworkOnly(const Scenario& scenario, const NetworkRunOptions& options);

}  // namespace tandem::sim
