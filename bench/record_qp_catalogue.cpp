// Records the QP catalogue of tests/data/qp_catalogue/: real DMPC problems
// from runs of shipped scenarios (on the model plant: the QPs do not depend
// on SUMO's round-off), at several horizons. From each run it keeps the
// problems that took the dense solver the most iterations, those it could
// not solve (infeasible hard boxes, whose soft re-solve follows), and a few
// evenly spaced ones. Usage: tandem_record_qp_catalogue OUT_DIR
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>

#include "control/qp/qp_solver.h"
#include "scenario/scenario_loader.h"
#include "sim/run.h"

namespace {

using namespace tandem;

struct Recorded {
  control::QpProblem problem;
  control::QpResult result;
  int call{};
};

// Solves with the dense backend and keeps every problem and its result.
class RecordingSolver final : public control::QpSolver {
 public:
  explicit RecordingSolver(std::vector<Recorded>& sink) : inner_(control::MakeDenseSolver()), sink_(sink) {}
  std::string name() const override { return "recording"; }

 private:
  control::QpResult DoSolve(const control::QpProblem& problem) const override {
    control::QpResult result = inner_->Solve(problem);
    sink_.push_back({problem, result, static_cast<int>(sink_.size())});
    return result;
  }
  std::unique_ptr<control::QpSolver> inner_;
  std::vector<Recorded>& sink_;
};

nlohmann::json Entries(const std::vector<control::QpEntry>& entries) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : entries) list.push_back({e.row, e.column, e.value});
  return list;
}

void Write(const std::filesystem::path& file, const std::string& source, const Recorded& r) {
  const control::QpProblem& p = r.problem;
  const nlohmann::json json = {{"source", source},
                               {"dense_status", control::QpStatusName(r.result.status)},
                               {"dense_iterations", r.result.iterations},
                               {"variables", p.variables()},
                               {"rows", p.rows()},
                               {"q", p.q},
                               {"lower", p.lower},
                               {"upper", p.upper},
                               {"hessian", Entries(p.hessian)},
                               {"constraints", Entries(p.constraints)},
                               {"row_lower", p.row_lower},
                               {"row_upper", p.row_upper}};
  std::ofstream(file) << json.dump() << '\n';
}

std::vector<const Recorded*> Chosen(const std::vector<Recorded>& all, std::size_t hardest, std::size_t spaced) {
  std::vector<const Recorded*> sorted;
  for (const Recorded& r : all) sorted.push_back(&r);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const Recorded* a, const Recorded* b) { return a->result.iterations > b->result.iterations; });
  std::vector<const Recorded*> chosen(sorted.begin(),
                                      sorted.begin() + static_cast<long>(std::min(hardest, sorted.size())));
  std::size_t failed = 0;
  for (const Recorded& r : all) {
    if (!r.result.ok() && failed < 2 && std::find(chosen.begin(), chosen.end(), &r) == chosen.end()) {
      chosen.push_back(&r);
      ++failed;
    }
  }
  for (std::size_t i = 1; i <= spaced && !all.empty(); ++i) {
    const Recorded* r = &all[i * all.size() / (spaced + 1)];
    if (std::find(chosen.begin(), chosen.end(), r) == chosen.end()) chosen.push_back(r);
  }
  return chosen;
}

}  // namespace

// Every QP of one run, for looking into a difference between backends.
int DumpRun(const std::filesystem::path& out, const std::string& file, const std::string& method_name) {
  const Scenario scenario = LoadScenario(file);
  std::vector<Recorded> recorded;
  sim::RunOptions options;
  options.method = *control::ParseMethod(method_name);
  options.plant = sim::PlantKind::kModel;
  options.out_dir = out / "run";
  options.force = true;
  options.show_progress = false;
  options.qp_solver_factory = [&] { return std::make_unique<RecordingSolver>(recorded); };
  sim::RunScenario(scenario, options);
  for (const Recorded& r : recorded) Write(out / ("call_" + std::to_string(r.call) + ".json"), file, r);
  std::cerr << recorded.size() << " QPs written to " << out.string() << "\n";
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 5 && std::string(argv[2]) == "--all") return DumpRun(argv[1], argv[3], argv[4]);
  if (argc != 2) {
    std::cerr << "usage: tandem_record_qp_catalogue OUT_DIR | OUT_DIR --all SCENARIO.yaml METHOD\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out);
  const std::filesystem::path scenarios = std::filesystem::path(TANDEM_SOURCE_DIR) / "scenarios";
  struct Case {
    const char* scenario;
    int horizon;
    std::size_t hardest, spaced;
  };
  const Case cases[] = {{"paper", 5, 3, 2},        {"paper", 10, 3, 1},        {"paper", 20, 2, 0},
                        {"hard_braking", 5, 3, 2}, {"hard_braking", 10, 2, 1}, {"sinusoid", 5, 3, 2},
                        {"sinusoid", 10, 2, 1},    {"tight_box", 5, 3, 2},     {"tight_box", 10, 2, 1},
                        {"tight_box", 20, 2, 0}};
  for (const Case& c : cases) {
    ScenarioLoadOptions load;
    load.overrides.push_back(ParseSetFlag("control.horizon_steps=" + std::to_string(c.horizon)));
    const Scenario scenario = LoadScenario(scenarios / (std::string(c.scenario) + ".yaml"), load);
    for (const control::Method method : {control::Method::kPredicted, control::Method::kWorstCase}) {
      std::vector<Recorded> recorded;
      sim::RunOptions options;
      options.method = method;
      options.plant = sim::PlantKind::kModel;
      options.out_dir = out / "runs" / (std::string(c.scenario) + "_" + control::MethodName(method));
      options.force = true;
      options.show_progress = false;
      options.qp_solver_factory = [&] { return std::make_unique<RecordingSolver>(recorded); };
      sim::RunScenario(scenario, options);
      int index = 0;
      for (const Recorded* r : Chosen(recorded, c.hardest, c.spaced)) {
        const std::string name = std::string(c.scenario) + "_h" + std::to_string(c.horizon) + "_" +
                                 control::MethodName(method) + "_" + std::to_string(index++);
        Write(out / (name + ".json"),
              std::string(c.scenario) + ".yaml, H = " + std::to_string(c.horizon) + ", " + control::MethodName(method) +
                  ", QP call " + std::to_string(r->call) + " of the run",
              *r);
      }
      std::cerr << c.scenario << " H=" << c.horizon << " " << control::MethodName(method) << ": " << recorded.size()
                << " QPs, kept " << index << "\n";
    }
  }
  std::filesystem::remove_all(out / "runs");
  return 0;
}
