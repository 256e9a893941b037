// A corridor of cells on SUMO (libsumo, in process), under the paper's
// method on two threads: scenarios/corridor.yaml as shipped (1000 vehicles,
// 10 cells, median of three runs), and the real-time factor by vehicles
// (100, 300, 1000) and cells (1, 3, 10). docs/benchmarks.md, "Corridor".
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <filesystem>
#include <limits>

#include "core/stats.h"
#include "scenario/scenario_loader.h"
#include "sim/run.h"

namespace {

using tandem::control::Method;

tandem::Scenario Corridor() {
  return tandem::LoadScenario(std::filesystem::path(TANDEM_SOURCE_DIR) / "scenarios" / "corridor.yaml");
}

// vehicles / 10 of corridor.yaml's platoons, taken evenly from its list so
// that they spread along the whole road, over `cells` cells spread evenly
// along the stretch they drive, each cell's path-loss midpoint at 0.6 of
// the spacing (so that a cell still serves at its border with a factor of
// 0.88, as the shipped corridor does), `steps` steps.
tandem::Scenario Cut(int vehicles, int cells, int steps) {
  tandem::Scenario scenario = Corridor();
  const std::size_t platoons = static_cast<std::size_t>(vehicles / 10);
  std::vector<tandem::Platoon> kept;
  std::vector<tandem::FlowSpec> flows;  // the default chain, platoon by platoon
  for (std::size_t i = 0; i < platoons; ++i) {
    const std::size_t p = i * scenario.platoons.size() / platoons;
    kept.push_back(scenario.platoons[p]);
    flows.insert(flows.end(), scenario.network.flows.begin() + static_cast<long>(9 * p),
                 scenario.network.flows.begin() + static_cast<long>(9 * p + 9));
  }
  scenario.platoons = kept;
  scenario.network.flows = flows;
  const std::vector<std::string> ids = tandem::VehicleIds(scenario);
  std::erase_if(scenario.references, [&](const tandem::ReferenceProfile& r) {
    return std::find(ids.begin(), ids.end(), r.vehicle) == ids.end();
  });
  scenario.steps = steps;
  double lo = std::numeric_limits<double>::max();
  double hi = std::numeric_limits<double>::lowest();
  for (const auto& platoon : scenario.platoons) {
    for (const auto& v : platoon.vehicles) {
      lo = std::min(lo, v.initial_position_m);
      hi = std::max(hi, v.initial_position_m + 35.0 * scenario.duration_s());
    }
  }
  const double spacing = (hi - lo) / cells;
  tandem::BaseStation model = scenario.network.base_stations.front();
  model.receiver_capacity = model.transmitter_capacity = std::max(20, 3 * vehicles / (2 * cells));
  scenario.network.base_stations.clear();
  for (int c = 0; c < cells; ++c) {
    tandem::BaseStation bs = model;
    bs.id = "bs" + std::to_string(c + 1);
    bs.x_m = lo + spacing * (c + 0.5);
    scenario.network.base_stations.push_back(bs);
  }
  scenario.network.channel.path_loss.midpoint_m = 0.6 * spacing;
  scenario.network.channel.path_loss.width_m = spacing / 20.0;
  scenario.network.backhaul.capacity = std::max(20, vehicles / cells);
  scenario.network.cells->range_m.reset();
  return scenario;
}

double PeakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void Run(benchmark::State& state, const tandem::Scenario& scenario) {
  tandem::sim::RunOptions options;
  options.method = Method::kPredicted;
  options.threads = 2;
  options.show_progress = false;
  options.out_dir = std::filesystem::temp_directory_path() / "tandem_bench_corridor";
  tandem::sim::RunSummary summary;
  for (auto _ : state) summary = tandem::sim::RunScenario(scenario, options);
  // One run per iteration, start-up and output files included, as a user's run.
  const double steps = summary.steps_done;
  const auto& phases = summary.phases;
  state.counters["vehicles"] = static_cast<double>(tandem::VehicleIds(scenario).size());
  state.counters["cells"] = static_cast<double>(scenario.network.base_stations.size());
  state.counters["real_time_factor"] = summary.real_time_factor;
  state.counters["ms_per_step"] = 1e3 * summary.wall_s / steps;
  state.counters["sumo_ms_per_step"] = (phases.advance_ms + phases.observe_ms) / steps;
  state.counters["rpnc_ms_per_step"] = (phases.plan_ms + phases.send_ms) / steps;
  state.counters["dmpc_ms_per_step"] = phases.decide_ms / steps;
  state.counters["record_ms_per_step"] = phases.record_ms / steps;
  state.counters["collisions"] = static_cast<double>(summary.collisions.size());
  state.counters["peak_rss_mb"] = PeakRssMb();
}

void BM_Corridor(benchmark::State& state) { Run(state, Corridor()); }

void BM_CorridorScaling(benchmark::State& state) {
  Run(state, Cut(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), 60));
}

BENCHMARK(BM_Corridor)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(false)
    ->UseRealTime();
BENCHMARK(BM_CorridorScaling)
    ->ArgsProduct({{100, 300, 1000}, {1, 3, 10}})
    ->ArgNames({"vehicles", "cells"})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
