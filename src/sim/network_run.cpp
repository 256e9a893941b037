#include "sim/network_run.h"

#include <chrono>
#include <cmath>
#include <fstream>

#include "core/errors.h"
#include "sim/network_outputs.h"
#include "sim/network_setup.h"
#include "sim/progress.h"

namespace tandem::sim {

NetworkRunResult RunNetworkOnly(const Scenario& scenario, const NetworkRunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::filesystem::create_directories(options.out_dir);
  NetworkSetup setup = BuildNetworkSetup(scenario);
  network::RpncNetwork network(setup.topology, setup.config, scenario.seed);

  std::vector<const VehicleSpec*> vehicles;
  for (const Platoon& platoon : scenario.platoons) {
    for (const VehicleSpec& v : platoon.vehicles) vehicles.push_back(&v);
  }
  std::vector<network::NodePosition> positions(setup.topology.nodes().size());
  for (std::size_t b = 0; b < setup.base_station_positions.size(); ++b) {
    positions[vehicles.size() + b] = setup.base_station_positions[b];
  }
  ProgressBar progress(scenario.name + " network", scenario.steps, options.show_progress);
  for (int k = 0; k < scenario.steps; ++k) {
    const double t = k * scenario.step_length_s;
    for (std::size_t v = 0; v < vehicles.size(); ++v) {
      positions[v] = {vehicles[v]->initial_position_m + vehicles[v]->initial_speed_mps * t, 0.0};
    }
    network.Step(k, positions);
    progress.Update(k + 1);
  }

  WriteTopologyJson(options.out_dir / "topology.json", network.topology());
  WritePacketsCsv(options.out_dir / "packets.csv", network);
  WriteHopsCsv(options.out_dir / "hops.csv", network);
  NetworkRunResult result;
  result.steps = scenario.steps;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::ordered_json summary = {{"scenario", scenario.name},
                                    {"mode", "network"},
                                    {"seed", scenario.seed},
                                    {"steps", scenario.steps},
                                    {"step_length_s", scenario.step_length_s},
                                    {"horizon_steps", setup.config.horizon_steps}};
  const nlohmann::ordered_json network_summary = NetworkSummary(network);
  for (auto it = network_summary.begin(); it != network_summary.end(); ++it) summary[it.key()] = it.value();
  summary["timing"] = {{"wall_s", result.wall_s}};
  const auto& packets = summary["packets"];
  result.promised = packets["promised"].get<int>();
  result.on_time_fraction = packets["on_time_fraction"].is_null() ? std::nan("") : packets["on_time_fraction"].get<double>();
  std::ofstream out(options.out_dir / "summary.json", std::ios::binary | std::ios::trunc);
  if (!out) throw RuntimeFailure("cannot write " + (options.out_dir / "summary.json").string());
  out << summary.dump(2) << '\n';
  return result;
}

}  // namespace tandem::sim
