#pragma once

#include <filesystem>

#include "scenario/scenario.h"
#include "sim/record/run_summary.h"

namespace tandem::sim {

struct NetworkRunOptions {
  std::filesystem::path out_dir;
  bool show_progress{true};
  bool force{false};
};

// `tandem network`: the communication realm alone, for the scenario's steps,
// through the same loop as every run. The plant is the exact vehicle model
// with no input, so vehicles move in straight lines along x from their
// initial positions at their initial speeds (y = 0); base stations stand
// where the scenario puts them; packets carry empty messages. Writes
// topology.json, packets.csv, hops.csv, steps.csv and summary.json
// (method "network").
RunSummary RunNetworkOnly(const Scenario& scenario, const NetworkRunOptions& options);

}  // namespace tandem::sim
