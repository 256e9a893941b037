// Whole co-simulation runs on SUMO (libsumo, in process): the time per
// simulated step, and the real-time factor, per scenario and method.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "scenario/scenario_loader.h"
#include "sim/run.h"

namespace {

void BM_CosimRun(benchmark::State& state, const char* scenario_name, tandem::control::Method method) {
  const tandem::Scenario scenario =
      tandem::LoadScenario(std::filesystem::path(TANDEM_SOURCE_DIR) / "scenarios" / scenario_name);
  tandem::sim::RunOptions options;
  options.method = method;
  options.show_progress = false;
  options.out_dir = std::filesystem::temp_directory_path() / "tandem_bench_cosim";
  double simulated_s = 0.0;
  double wall_s = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const auto summary = tandem::sim::RunScenario(scenario, options);
    simulated_s += summary.steps_done * summary.step_length_s;
    wall_s += summary.wall_s;
    steps += summary.steps_done;
  }
  // Includes SUMO's start-up and the output files, as a user's run does.
  state.counters["steps"] = static_cast<double>(scenario.steps);
  state.counters["ms_per_step"] = 1e3 * wall_s / static_cast<double>(steps);
  state.counters["real_time_factor"] = simulated_s / wall_s;
}

BENCHMARK_CAPTURE(BM_CosimRun, paper_cacc, "paper.yaml", tandem::control::Method::kCacc)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CosimRun, quickstart_cacc, "quickstart.yaml", tandem::control::Method::kCacc)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
