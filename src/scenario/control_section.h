#pragma once

#include <optional>

#include "scenario/scenario.h"
#include "scenario/yaml_fields.h"

// The scenario's control-realm sections: `control` (with `control.codesign`),
// `cacc`, `ploeg` and `vehicle`. Internal to the scenario loader.
namespace tandem::scenario_detail {

// A horizon beyond which the controllers' QPs (H^2 entries per vehicle) and
// R-PNC's MILP outgrow a workstation (docs/reliability.md).
inline constexpr int kMostHorizonSteps = 50;

ControlConfig ReadControl(std::optional<MapReader> reader);
CaccConfig ReadCacc(std::optional<MapReader> reader);
PloegConfig ReadPloeg(std::optional<MapReader> reader);
VehicleDynamics ReadVehicle(std::optional<MapReader> reader);

}  // namespace tandem::scenario_detail
