#include "sim/compare.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/number_format.h"
#include "core/stats.h"
#include "sim/run_outputs.h"

namespace tandem::sim {

std::vector<PaperRow> PaperTable() {
  return {{"worst-case", {0.0, 275.55, 288.37}, 563.92}, {"predicted", {1.52, 141.56, 248.33}, 391.41}};
}

namespace {

MethodResult FromRunSummary(const RunSummary& summary) {
  MethodResult r;
  r.method = summary.method;
  r.vehicles = summary.vehicles;
  for (const VehicleMetrics& v : r.vehicles) r.total_cost += v.cost;
  r.collisions = static_cast<int>(summary.collisions.size());
  r.bound_violations = summary.bound_violations;
  r.max_violation = summary.max_violation;
  r.fallbacks = summary.fallbacks;
  r.prediction_failures = summary.prediction_failures;
  r.dmpc_ms = summary.dmpc_ms;
  return r;
}

std::optional<DmpcMethod> DmpcOf(Method method) {
  if (method == Method::kCacc) return std::nullopt;
  return ParseDmpcMethod(MethodName(method));
}

}  // namespace

std::vector<MethodResult> RunComparison(const Scenario& scenario, const CompareOptions& options) {
  std::filesystem::create_directories(options.out_dir);
  std::vector<MethodResult> results;
  nlohmann::ordered_json methods = nlohmann::ordered_json::object();
  for (Method method : options.methods) {
    const std::filesystem::path dir = options.out_dir / MethodName(method);
    MethodResult r;
    if (options.plant == Plant::kSumo) {
      RunOptions run;
      run.method = method;
      run.out_dir = dir;
      run.qp_backend = options.qp_backend;
      run.show_progress = options.show_progress;
      run.traci_port = options.traci_port;
      r = FromRunSummary(RunScenario(scenario, run));
    } else {
      const auto dmpc = DmpcOf(method);
      if (!dmpc) continue;  // the model plant runs the DMPC methods only
      ModelPlantOptions run;
      run.out_dir = dir;
      run.qp_backend = options.qp_backend;
      run.show_progress = options.show_progress;
      r = RunModelPlant(scenario, *dmpc, run);
    }
    methods[r.method] = {{"total_cost", r.total_cost},
                         {"vehicles", CostsJson(r.vehicles)},
                         {"collisions", r.collisions},
                         {"bound_violations", r.bound_violations},
                         {"max_violation", r.max_violation},
                         {"fallbacks", r.fallbacks},
                         {"prediction_failures", r.prediction_failures},
                         {"timing", {{"dmpc_ms", {{"median", Median(r.dmpc_ms)}, {"p95", Quantile(r.dmpc_ms, 0.95)}}}}}};
    results.push_back(std::move(r));
  }
  nlohmann::ordered_json comparison = {{"scenario", scenario.name},
                                       {"seed", scenario.seed},
                                       {"plant", options.plant == Plant::kSumo ? "sumo" : "model"},
                                       {"qp_backend", options.qp_backend},
                                       {"leader_measure", "state and input deviation from the reference (method.md 2.7)"},
                                       {"methods", methods}};
  if (scenario.name == "paper") {
    nlohmann::ordered_json paper = nlohmann::ordered_json::object();
    for (const PaperRow& row : PaperTable()) paper[row.method] = {{"vehicles", row.vehicles}, {"total_cost", row.total}};
    comparison["paper"] = paper;
  }
  std::ofstream out(options.out_dir / "comparison.json", std::ios::binary | std::ios::trunc);
  if (!out) throw RuntimeFailure("cannot write " + (options.out_dir / "comparison.json").string());
  out << comparison.dump(2) << '\n';
  return results;
}

std::vector<SweepCell> RunWeightSweep(const Scenario& scenario, const CompareOptions& options) {
  std::vector<SweepCell> cells;
  nlohmann::ordered_json table = nlohmann::ordered_json::array();
  for (double r : {0.01, 0.1, 1.0}) {
    for (double qv : {0.1, 1.0}) {
      Scenario variant = scenario;
      variant.control.weights.input = r;
      variant.control.weights.speed = qv;
      CompareOptions cell_options = options;
      // Appended, not "r" + ...: GCC 12 warns falsely (-Wrestrict) on that form.
      cell_options.out_dir = options.out_dir / std::string("r").append(FormatDouble(r)).append("_qv").append(FormatDouble(qv));
      SweepCell cell{r, qv, RunComparison(variant, cell_options)};
      nlohmann::ordered_json totals = nlohmann::ordered_json::object();
      for (const MethodResult& m : cell.results) totals[m.method] = m.total_cost;
      table.push_back({{"input_weight", r}, {"speed_weight", qv}, {"total_cost", totals}});
      cells.push_back(std::move(cell));
    }
  }
  std::ofstream out(options.out_dir / "sweep.json", std::ios::binary | std::ios::trunc);
  if (!out) throw RuntimeFailure("cannot write " + (options.out_dir / "sweep.json").string());
  out << nlohmann::ordered_json{{"scenario", scenario.name}, {"seed", scenario.seed}, {"cells", table}}.dump(2) << '\n';
  return cells;
}

}  // namespace tandem::sim
