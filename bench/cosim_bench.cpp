// Whole co-simulation runs on SUMO (libsumo, in process): the time per
// simulated step and the real-time factor, by platoon size and QP backend,
// under the paper's method (issue "Speed": 3, 20 and 100 vehicles, and ten
// platoons of five sharing one cell).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/stats.h"
#include "scenario/scenario_loader.h"
#include "sim/run.h"

namespace {

using tandem::control::Method;
using tandem::control::QpBackend;

tandem::Scenario Load(const char* name) {
  return tandem::LoadScenario(std::filesystem::path(TANDEM_SOURCE_DIR) / "scenarios" / name);
}

// long_platoon.yaml's first `vehicles` vehicles (its flows are the default
// chain), as the String tests cut it.
tandem::Scenario LongPlatoon(std::size_t vehicles) {
  tandem::Scenario scenario = Load("long_platoon.yaml");
  scenario.platoons.front().vehicles.resize(vehicles);
  scenario.network.flows.resize(vehicles - 1);
  return scenario;
}

void Run(benchmark::State& state, const tandem::Scenario& scenario, Method method, QpBackend backend) {
  tandem::sim::RunOptions options;
  options.method = method;
  options.qp_backend = backend;
  options.show_progress = false;
  options.out_dir = std::filesystem::temp_directory_path() / "tandem_bench_cosim";
  double simulated_s = 0.0;
  double wall_s = 0.0;
  long steps = 0;
  double rpnc_ms = 0.0;
  double dmpc_ms = 0.0;
  for (auto _ : state) {
    const auto summary = tandem::sim::RunScenario(scenario, options);
    simulated_s += summary.steps_done * summary.step_length_s;
    wall_s += summary.wall_s;
    steps += summary.steps_done;
    rpnc_ms = summary.rpnc_ms.Quantile(0.5);
    dmpc_ms = summary.dmpc_ms.Quantile(0.5);
  }
  // Includes SUMO's start-up and the output files, as a user's run does.
  state.counters["vehicles"] = static_cast<double>(tandem::VehicleIds(scenario).size());
  state.counters["ms_per_step"] = 1e3 * wall_s / static_cast<double>(steps);
  state.counters["real_time_factor"] = simulated_s / wall_s;
  state.counters["rpnc_median_ms"] = rpnc_ms;
  state.counters["follower_dmpc_median_ms"] = dmpc_ms;
}

void BM_Paper(benchmark::State& state, QpBackend backend) {
  Run(state, Load("paper.yaml"), Method::kPredicted, backend);
}
// What a user sees: `tandem run scenarios/paper.yaml` as a process of its
// own (a fresh process per run: SUMO, CBC and the code pages cold), its
// figure read from the summary.json it wrote. BM_Paper's runs share one warm
// process; its figure is a little higher.
void BM_PaperAsAUserRunsIt(benchmark::State& state) {
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "tandem_bench_paper_process";
  const std::string command = std::string(TANDEM_EXECUTABLE) + " run " + TANDEM_SOURCE_DIR +
                              "/scenarios/paper.yaml --no-render --quiet --force --out " + out.string();
  std::vector<double> factors;
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError("tandem run failed");
      return;
    }
    std::ifstream in(out / "summary.json");
    factors.push_back(nlohmann::json::parse(in).at("real_time_factor").get<double>());
  }
  state.counters["real_time_factor"] = tandem::Median(factors);
}
void BM_Twenty(benchmark::State& state, QpBackend backend) { Run(state, LongPlatoon(20), Method::kPredicted, backend); }
void BM_Hundred(benchmark::State& state, QpBackend backend) {
  Run(state, LongPlatoon(100), Method::kPredicted, backend);
}
void BM_TenPlatoons(benchmark::State& state, QpBackend backend) {
  Run(state, Load("ten_platoons.yaml"), Method::kPredicted, backend);
}

BENCHMARK_CAPTURE(BM_Paper, clp, QpBackend::kClp)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(BM_Paper, dense, QpBackend::kDense)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK(BM_PaperAsAUserRunsIt)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(BM_Twenty, clp, QpBackend::kClp)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_Twenty, dense, QpBackend::kDense)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_Hundred, clp, QpBackend::kClp)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Hundred, dense, QpBackend::kDense)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_TenPlatoons, clp, QpBackend::kClp)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_TenPlatoons, dense, QpBackend::kDense)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
