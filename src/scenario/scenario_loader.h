#pragma once

#include <filesystem>

#include "scenario/scenario.h"

namespace tandem {

// Parses and validates a scenario file (schema: docs/scenario.md). Throws
// InputError naming the file, the line, the field, the bad value and what was
// expected. Relative paths inside the file are resolved against its folder.
Scenario LoadScenario(const std::filesystem::path& file);

// The vehicle ids of all platoons, in platoon order.
std::vector<std::string> VehicleIds(const Scenario& scenario);

}  // namespace tandem
