#include "sim/compare.h"

#include "core/number_format.h"
#include "sim/process/run_folder.h"

namespace tandem::sim {

std::vector<PaperRow> PaperTable() {
  return {{"worst-case", {0.0, 275.55, 288.37}, 563.92}, {"predicted", {1.52, 141.56, 248.33}, 391.41}};
}

std::vector<RunSummary> RunComparison(const Scenario& scenario, const CompareOptions& options) {
  const RunFolder folder(options.out_dir, RunFolderOptions{options.force, {}, ProtectedPaths(scenario), "compare"});
  std::vector<RunSummary> results;
  nlohmann::ordered_json methods = nlohmann::ordered_json::object();
  for (control::Method method : options.methods) {
    RunOptions run;
    run.method = method;
    run.plant = options.plant;
    run.out_dir = options.out_dir / control::MethodName(method);
    run.qp_backend = options.qp_backend;
    run.show_progress = options.show_progress;
    run.traci_port = options.traci_port;
    run.command_line = options.command_line;
    run.threads = options.threads;
    RunSummary r = RunScenario(scenario, run);
    methods[r.method] = ComparisonEntryJson(r);
    results.push_back(std::move(r));
  }
  nlohmann::ordered_json comparison = {
      {"scenario", scenario.name},
      {"seed", scenario.seed},
      {"plant", PlantKindName(options.plant)},
      {"qp_backend", control::QpBackendName(options.qp_backend)},
      {"leader_measure", "state and input deviation from the reference (docs/method.md 2.7)"},
      {"methods", methods}};
  if (scenario.name == "paper") {
    nlohmann::ordered_json paper = nlohmann::ordered_json::object();
    for (const PaperRow& row : PaperTable())
      paper[row.method] = {{"vehicles", row.vehicles}, {"total_cost", row.total}};
    comparison["paper"] = paper;
  }
  WriteJsonFile(options.out_dir / "comparison.json", comparison);
  return results;
}

std::vector<SweepCell> RunWeightSweep(const Scenario& scenario, const CompareOptions& options) {
  const RunFolder folder(options.out_dir, RunFolderOptions{options.force, {}, ProtectedPaths(scenario), "sweep"});
  std::vector<SweepCell> cells;
  nlohmann::ordered_json table = nlohmann::ordered_json::array();
  for (double r : {0.01, 0.1, 1.0}) {
    for (double qv : {0.1, 1.0}) {
      Scenario variant = scenario;
      variant.control.weights.input = r;
      variant.control.weights.speed = qv;
      CompareOptions cell_options = options;
      // Appended, not "r" + ...: GCC 12 warns falsely (-Wrestrict) on that form.
      cell_options.out_dir =
          options.out_dir / std::string("r").append(FormatDouble(r)).append("_qv").append(FormatDouble(qv));
      SweepCell cell{r, qv, RunComparison(variant, cell_options)};
      nlohmann::ordered_json totals = nlohmann::ordered_json::object();
      for (const RunSummary& m : cell.results) totals[m.method] = m.total_cost();
      table.push_back({{"input_weight", r}, {"speed_weight", qv}, {"total_cost", totals}});
      cells.push_back(std::move(cell));
    }
  }
  WriteJsonFile(options.out_dir / "sweep.json",
                nlohmann::ordered_json{{"scenario", scenario.name}, {"seed", scenario.seed}, {"cells", table}});
  return cells;
}

}  // namespace tandem::sim
