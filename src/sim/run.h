#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "sim/metrics.h"

namespace tandem::sim {

// The control methods that `tandem run --method` accepts: the paper's three
// DMPC methods over the R-PNC network, and the PATH CACC over an ideal one.
enum class Method { kPredicted, kWorstCase, kZeroDelay, kCacc };

std::optional<Method> ParseMethod(const std::string& name);
std::string MethodName(Method method);
std::vector<std::string> MethodNames();

struct RunOptions {
  Method method{Method::kCacc};
  std::filesystem::path out_dir;
  std::optional<int> traci_port;
  std::string traci_host{"localhost"};
  bool show_progress{true};  // false (--quiet) also keeps SUMO's warnings off the console
  std::string qp_backend{"clp"};
};

struct CollisionEvent {
  int step{};
  std::string collider;
  std::string victim;
  std::string lane_id;
};

struct RunSummary {
  std::string scenario;
  std::filesystem::path scenario_file;
  std::string method;
  std::uint64_t seed{};
  int steps_planned{};
  int steps_done{};
  double step_length_s{};
  std::string sumo_backend;
  std::string sumo_version;
  std::vector<VehicleMetrics> vehicles;
  std::vector<BaseStation> base_stations;  // where the scenario puts them, for renderers
  std::vector<CollisionEvent> collisions;
  int speed_clamps{};  // commands that would have taken a speed below zero
  int fallbacks{};         // DMPC vehicle-steps that needed the soft re-solve or the previous plan
  int bound_violations{};  // follower-steps outside the relative-state box
  double max_violation{};
  int prediction_failures{};  // follower-steps holding older information than counted on
  std::vector<double> dmpc_ms;  // per vehicle per step, both stages
  std::vector<double> rpnc_ms;  // per step
  std::optional<nlohmann::ordered_json> network;  // NetworkSummary, for the DMPC methods
  bool completed{false};
  std::string failure;  // why the run stopped early, when it did
  double wall_s{};
  double real_time_factor{};  // simulated time / wall time
};

// Runs a scenario on SUMO and writes steps.csv, timing.csv, summary.json,
// fcd.xml and sumo.log into options.out_dir, and for the DMPC methods
// packets.csv and hops.csv (docs/outputs.md). A failure during the run
// (a dropped TraCI connection, a SUMO error) still writes summary.json with
// completed = false, keeps every row already written, then throws
// RuntimeFailure.
RunSummary RunScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace tandem::sim
