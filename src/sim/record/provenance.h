#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace tandem::sim {

// Where a run folder came from (docs/outputs.md). Everything here that
// changes from one run to the next (the start time, the host) stays in
// provenance.json, out of the files that must be byte-identical.
struct Provenance {
  std::string method;
  std::string plant;
  std::string qp_backend;
  std::string sumo_backend;  // "libsumo", "traci"; empty for the model plant
  std::string sumo_version;
  std::vector<std::string> command_line;  // as typed; empty when Tandem is used as a library
};

// Writes DIR/scenario.resolved.yaml (ResolvedScenarioYaml) and DIR/provenance.json.
void WriteProvenance(const std::filesystem::path& dir, const Scenario& scenario, const Provenance& provenance);

}  // namespace tandem::sim
