#pragma once

#include "scenario/scenario.h"
#include "scenario/yaml_fields.h"

// The scenario's `network.cells` and `network.backhaul` sections (a
// corridor of cells, docs/scenario.md). Internal to the scenario loader.
namespace tandem::scenario_detail {

// network.cells and network.backhaul into `network`, whose base stations
// and v2v_links are read already.
void ReadCorridor(MapReader& network_reader, NetworkConfig& network);

}  // namespace tandem::scenario_detail
