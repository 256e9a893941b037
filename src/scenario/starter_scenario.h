#pragma once

#include <filesystem>
#include <string>

namespace tandem {

struct StarterOptions {
  std::filesystem::path network_file;  // a SUMO .net.xml (or empty, with config_file)
  // A user's .sumocfg instead: its network, route files, begin and step
  // length, through sumo.config.
  std::filesystem::path config_file;
  std::filesystem::path scenario_file;  // where the scenario will be written (paths are relative to it)
  int vehicles{3};
  std::string name;  // default: the network file's stem
};

// `tandem init`: a scenario that runs on the user's network as it is. It
// picks the longest drivable route (the longest of the shortest routes
// between passenger edges whose first edge holds the platoon), sets the
// platoon on its first edge below the route's speed limits, sizes the run to
// fit the route, and places one base station 50 m beside the route's middle.
// Throws InputError when the network has no route that fits a platoon.
std::string StarterScenarioYaml(const StarterOptions& options);

}  // namespace tandem
