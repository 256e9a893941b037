#include "scenario/sumo_section.h"

#include <algorithm>

#include "scenario/sumo_config_file.h"

namespace tandem::scenario_detail {
namespace {

std::filesystem::path Resolve(const std::filesystem::path& dir, const std::string& name) {
  std::error_code error;
  std::filesystem::path path = std::filesystem::weakly_canonical(dir / name, error);
  return error ? dir / name : path;
}

std::vector<std::filesystem::path> ReadFiles(MapReader& reader, const std::string& key,
                                             const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  if (!reader.Has(key)) return files;
  for (const std::string& name : reader.TextList(key)) {
    const std::filesystem::path path = Resolve(dir, name);
    std::error_code error;
    reader.Check(std::filesystem::is_regular_file(path, error) && !error, key,
                 "existing files (looked for " + path.string() + ")");
    files.push_back(path);
  }
  return files;
}

// "--fcd-output=x" and "-c" both name an option: its name without dashes or value.
std::string OptionName(const std::string& word) {
  const std::size_t start = word.find_first_not_of('-');
  const std::size_t end = word.find('=');
  return start == std::string::npos ? ""
                                    : word.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

std::vector<std::string> ReadExtraArgs(MapReader& reader) {
  if (!reader.Has("extra_args")) return {};
  std::vector<std::string> args = reader.TextList("extra_args");
  reader.Check(args.front().rfind('-', 0) == 0, "extra_args",
               "SUMO options, starting with an option such as \"--lateral-resolution\" (got '" + args.front() + "')");
  for (const std::string& word : args) {
    if (word.rfind('-', 0) != 0) continue;
    const std::string name = OptionName(word);
    for (const ControlledOption& option : ControlledSumoOptions()) {
      reader.Check(name != option.name, "extra_args",
                   "options Tandem does not set itself ('" + word + "': " + option.reason + ")");
    }
  }
  return args;
}

}  // namespace

const std::vector<ControlledOption>& ControlledSumoOptions() {
  static const std::vector<ControlledOption> options = {
      {"net-file", "the network is sumo.network"},
      {"n", "the network is sumo.network"},
      {"configuration-file", "Tandem writes the configuration (run.sumocfg in the run folder)"},
      {"c", "Tandem writes the configuration (run.sumocfg in the run folder)"},
      {"additional-files", "use sumo.additional_files"},
      {"a", "use sumo.additional_files"},
      {"route-files", "use sumo.route_files"},
      {"r", "use sumo.route_files"},
      {"step-length", "the step is the scenario's step_length_s"},
      {"step-method.ballistic", "the ballistic update is the vehicle model of docs/method.md 3"},
      {"begin", "use sumo.begin_s"},
      {"b", "use sumo.begin_s"},
      {"end", "the run lasts the scenario's steps"},
      {"e", "the run lasts the scenario's steps"},
      {"seed", "the seed is the scenario's (or --seed)"},
      {"random", "the seed is the scenario's (or --seed)"},
      {"collision.action", "collisions are counted, never resolved"},
      {"collision.mingap-factor", "collisions are real overlaps"},
      {"collision.check-junctions", "collisions are checked everywhere"},
      {"time-to-teleport", "a platoon vehicle must never be teleported"},
      {"fcd-output", "Tandem writes fcd.xml"},
      {"message-log", "Tandem writes sumo.log"},
      {"error-log", "Tandem writes sumo.log"},
      {"log", "Tandem writes sumo.log"},
      {"tripinfo-output", "use sumo.outputs.tripinfo"},
      {"emission-output", "use sumo.outputs.emission"},
      {"remote-port", "Tandem connects (tandem run --traci or --gui)"},
      {"no-warnings", "Tandem shows SUMO's warnings above its progress bar"},
      {"W", "Tandem shows SUMO's warnings above its progress bar"},
      {"precision", "Tandem's outputs are written at a fixed precision"},
  };
  return options;
}

SumoSetup ReadSumo(MapReader reader, const std::filesystem::path& scenario_dir,
                   std::optional<double>& config_step_length_s) {
  SumoSetup sumo;
  SumoConfigFile config;
  if (reader.Has("config")) {
    sumo.config_file = Resolve(scenario_dir, reader.Text("config"));
    std::error_code error;
    reader.Check(std::filesystem::is_regular_file(*sumo.config_file, error) && !error, "config",
                 "an existing SUMO configuration file (looked for " + sumo.config_file->string() + ")");
    config = ReadSumoConfigFile(*sumo.config_file);
    reader.Check(config.network_file.has_value() != reader.Has("network"), "network",
                 config.network_file ? "no network beside sumo.config, whose net-file names one"
                                     : "a network: " + sumo.config_file->filename().string() + " names no net-file");
    config_step_length_s = config.step_length_s;
  }
  sumo.network_file = config.network_file ? *config.network_file : Resolve(scenario_dir, reader.Text("network"));
  std::error_code error;
  const bool is_file = std::filesystem::is_regular_file(sumo.network_file, error) && !error;
  reader.Check(is_file, config.network_file ? "config" : "network",
               "an existing SUMO network file (looked for " + sumo.network_file.string() +
                   (error ? ": " + error.message() : std::string()) + ")");
  sumo.route_edges = reader.TextList("route");
  sumo.loop = reader.Boolean("loop", false);
  // The configuration's files first, then the scenario's own.
  sumo.additional_files = config.additional_files;
  sumo.route_files = config.route_files;
  for (auto& file : ReadFiles(reader, "additional_files", scenario_dir)) sumo.additional_files.push_back(file);
  for (auto& file : ReadFiles(reader, "route_files", scenario_dir)) sumo.route_files.push_back(file);
  sumo.begin_s = reader.Number("begin_s", config.begin_s.value_or(0.0));
  reader.Check(sumo.begin_s >= 0.0, "begin_s", "a time >= 0 s");
  sumo.extra_args = ReadExtraArgs(reader);
  if (auto outputs = reader.Child("outputs")) {
    sumo.outputs.tripinfo = outputs->Boolean("tripinfo", false);
    sumo.outputs.emission = outputs->Boolean("emission", false);
    outputs->Finish();
  }
  reader.Finish();
  return sumo;
}

void CheckRoute(MapReader& reader, const std::string& field, const std::vector<std::string>& route, const SumoNet& net,
                const std::filesystem::path& network_file) {
  for (std::size_t i = 0; i < route.size(); ++i) {
    reader.Check(
        net.edges.count(route[i]) == 1, field,
        "edges of the network ('" + route[i] + "' is not an edge of " + network_file.filename().string() + ")");
    if (i > 0) {
      reader.Check(net.Connects(route[i - 1], route[i]), field,
                   "edges that each lead to the next ('" + route[i - 1] + "' has no connection to '" + route[i] + "')");
    }
  }
}

RouteFacts FactsOf(const std::vector<std::string>& route, const SumoNet& net) {
  RouteFacts facts;
  facts.first_edge = route.front();
  const SumoEdge& first = net.edges.at(facts.first_edge);
  facts.first_edge_length_m = first.length_m();
  facts.first_edge_lanes = static_cast<int>(first.lanes.size());
  for (const SumoLane& lane : first.lanes) facts.first_lane_speed_limits_mps.push_back(lane.speed_limit_mps);
  return facts;
}

}  // namespace tandem::scenario_detail
