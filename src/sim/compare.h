#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "control/method.h"
#include "control/qp/qp_solver.h"
#include "scenario/scenario.h"
#include "sim/record/run_summary.h"
#include "sim/run.h"

namespace tandem::sim {

struct CompareOptions {
  std::filesystem::path out_dir;
  PlantKind plant{PlantKind::kSumo};
  control::QpBackend qp_backend{control::QpBackend::kDense};
  bool show_progress{true};
  std::vector<control::Method> methods = control::AllMethods();
  std::optional<int> traci_port;
  bool force{false};
  std::vector<std::string> command_line;  // for each run's provenance.json
  int threads{1};                         // as RunOptions::threads
};

// The paper's table (its Table 1), for the paper's scenario.
struct PaperRow {
  std::string method;
  std::vector<double> vehicles;
  double total{};
};
std::vector<PaperRow> PaperTable();

// Every method on the same scenario and seed, hence the same channel luck,
// on SUMO or on the exact vehicle model. Writes DIR/<method>/ and
// DIR/comparison.json (docs/outputs.md).
std::vector<RunSummary> RunComparison(const Scenario& scenario, const CompareOptions& options);

// docs/method.md 2.7's sensitivity table: the comparison for every input
// weight r in {0.01, 0.1, 1} and speed weight q_v in {0.1, 1}, the rest of
// the scenario unchanged. Writes DIR/sweep.json and DIR/r<r>_qv<qv>/.
struct SweepCell {
  double input_weight{};
  double speed_weight{};
  std::vector<RunSummary> results;
};
std::vector<SweepCell> RunWeightSweep(const Scenario& scenario, const CompareOptions& options);

}  // namespace tandem::sim
