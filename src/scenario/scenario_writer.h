#pragma once

#include <string>

#include "scenario/scenario.h"

namespace tandem {

// The scenario as YAML with every field spelled out: defaults filled in,
// --set overrides and --seed applied, paths absolute. Loading it gives the
// same Scenario (a test says so), so a run folder's scenario.resolved.yaml
// reruns the run without the original file or command line.
std::string ResolvedScenarioYaml(const Scenario& scenario);

}  // namespace tandem
