#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace tandem {

// What a SUMO configuration (.sumocfg, as `sumo --save-configuration`
// writes it) gives a scenario through `sumo.config` (docs/scenario.md): the
// network, the route and additional files (absolute, resolved against the
// configuration's folder), the begin time and the step length. Its other
// options are not taken: the scenario's `sumo.extra_args` passes options.
struct SumoConfigFile {
  std::optional<std::filesystem::path> network_file;
  std::vector<std::filesystem::path> route_files;
  std::vector<std::filesystem::path> additional_files;
  std::optional<double> begin_s;
  std::optional<double> step_length_s;
};

// Reads `file`; an InputError names the file, the line, the option and the
// value where one is wrong.
SumoConfigFile ReadSumoConfigFile(const std::filesystem::path& file);

// Whether `file` looks like a SUMO configuration rather than a scenario
// (its name ends in .sumocfg, or it starts with an XML element), so that
// `tandem run my.sumocfg` can say what to do instead of a YAML error.
bool LooksLikeSumoConfig(const std::filesystem::path& file);

}  // namespace tandem
