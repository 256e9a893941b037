#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/dmpc_platoon.h"
#include "sim/metrics.h"

namespace tandem::sim {

struct MethodResult {
  std::string method;
  std::vector<VehicleMetrics> vehicles;
  double total_cost{};
  int collisions{};         // steps at which a gap was negative
  int bound_violations{};   // follower-steps outside the relative-state box
  double max_violation{};   // the largest excess over the box seen
  int fallbacks{};          // vehicle-steps that needed the soft re-solve or the previous plan
  int prediction_failures{};
  std::vector<double> dmpc_ms;  // per vehicle per step, both stages
};

struct ModelPlantOptions {
  std::filesystem::path out_dir;  // steps.csv and summary.json go here
  std::string qp_backend{"clp"};
  bool show_progress{true};
};

// One method on the exact vehicle model (method.md 2.1) as the plant: this
// run is not SUMO. The network is the scenario's R-PNC, with the vehicles at
// their model positions (x along the route, y = 0); zero-delay uses none.
MethodResult RunModelPlant(const Scenario& scenario, DmpcMethod method, const ModelPlantOptions& options);

}  // namespace tandem::sim
