#pragma once

#include "scenario/scenario.h"
#include "scenario/yaml_fields.h"

// The scenario's `network.cells` and `network.backhaul` sections (a
// corridor of cells, docs/scenario.md). Internal to the scenario loader.
namespace tandem::scenario_detail {

CellsConfig ReadCells(MapReader& reader);
BackhaulConfig ReadBackhaul(MapReader& reader);

}  // namespace tandem::scenario_detail
