#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/model_plant.h"
#include "sim/run.h"

namespace tandem::sim {

enum class Plant { kSumo, kModel };

struct CompareOptions {
  std::filesystem::path out_dir;
  Plant plant{Plant::kSumo};
  std::string qp_backend{"clp"};
  bool show_progress{true};
  // Default: the paper's three methods, and cacc on SUMO.
  std::vector<Method> methods{Method::kPredicted, Method::kWorstCase, Method::kZeroDelay, Method::kCacc};
  std::optional<int> traci_port;
};

// The paper's table (its Table 1), for the paper's scenario.
struct PaperRow {
  std::string method;
  std::vector<double> vehicles;
  double total{};
};
std::vector<PaperRow> PaperTable();

// Every method on the same scenario and seed, hence the same channel luck,
// on SUMO or on the exact vehicle model (which runs the DMPC methods only).
// Writes DIR/<method>/ and DIR/comparison.json (docs/outputs.md).
std::vector<MethodResult> RunComparison(const Scenario& scenario, const CompareOptions& options);

// method.md 2.7's sensitivity table: the comparison for every input weight
// r in {0.01, 0.1, 1} and speed weight q_v in {0.1, 1}, the rest of the
// scenario unchanged. Writes DIR/sweep.json and DIR/r<r>_qv<qv>/.
struct SweepCell {
  double input_weight{};
  double speed_weight{};
  std::vector<MethodResult> results;
};
std::vector<SweepCell> RunWeightSweep(const Scenario& scenario, const CompareOptions& options);

}  // namespace tandem::sim
