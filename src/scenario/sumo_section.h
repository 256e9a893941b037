#pragma once

#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/sumo_net.h"
#include "scenario/yaml_fields.h"

// The scenario's `sumo` section and the checks of routes against the
// network. Internal to the scenario loader.
namespace tandem::scenario_detail {

// `config_step_length_s`: the step-length of sumo.config's file, where it
// names one, for the loader to check against step_length_s.
SumoSetup ReadSumo(MapReader reader, const std::filesystem::path& scenario_dir,
                   std::optional<double>& config_step_length_s);

// The SUMO options that Tandem sets itself (sumo.extra_args may not), with the reason.
struct ControlledOption {
  const char* name;
  const char* reason;
};
const std::vector<ControlledOption>& ControlledSumoOptions();

// A route against the network: every edge exists and each leads to the
// next (SUMO would repair a gap silently); `field` names it in errors.
void CheckRoute(MapReader& reader, const std::string& field, const std::vector<std::string>& route, const SumoNet& net,
                const std::filesystem::path& network_file);

// What a platoon's vehicles must fit: its route as the network has it.
// Without the network check every limit is open.
struct RouteFacts {
  std::string first_edge;
  double first_edge_length_m{std::numeric_limits<double>::infinity()};
  int first_edge_lanes{std::numeric_limits<int>::max()};  // where the platoon starts
  std::vector<double> first_lane_speed_limits_mps;        // by lane index, on the first edge
  double SpeedLimit(int lane) const {
    return lane < static_cast<int>(first_lane_speed_limits_mps.size())
               ? first_lane_speed_limits_mps[static_cast<std::size_t>(lane)]
               : std::numeric_limits<double>::infinity();
  }
};

RouteFacts FactsOf(const std::vector<std::string>& route, const SumoNet& net);

}  // namespace tandem::scenario_detail
