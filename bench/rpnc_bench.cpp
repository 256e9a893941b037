// The R-PNC step (docs/method.md 1.5): build and solve the MILP, publish, transmit.
// One platoon of N vehicles with a flow per predecessor-follower pair through
// one base station, for N = 3 to 100 and H_net = 5, 10, 20; the base station
// serves one hop each way per step (contended), or 2N (roomy: flow by flow).
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "core/stats.h"
#include "network/rpnc.h"

namespace {

using namespace tandem::network;

void BM_RpncStep(benchmark::State& state) {
  const int vehicles = static_cast<int>(state.range(0));
  const int horizon = static_cast<int>(state.range(1));
  const bool bad_channel = state.range(2) != 0;
  const int capacity = state.range(3) != 0 ? 2 * vehicles : 1;
  std::vector<std::string> ids;
  for (int v = 0; v < vehicles; ++v) ids.push_back(std::string("v").append(std::to_string(v)));
  const Topology topology = BuildCellular(ids, {{"bs", capacity, capacity}}, false);
  RpncConfig config;
  config.chain = bad_channel ? GilbertElliott(0.9, 0.5, 0.1, 0.2) : GilbertElliott(0.998, 0.9, 0.02, 0.5);
  config.horizon_steps = horizon;
  for (int v = 1; v < vehicles; ++v) config.flows.push_back({"f", v - 1, v, 1, std::nullopt});
  std::vector<NodePosition> positions(topology.nodes().size());
  for (int v = 0; v < vehicles; ++v) positions[static_cast<std::size_t>(v)] = {-15.0 * v, 0.0};
  positions.back() = {100.0, 50.0};
  RpncNetwork network(topology, config, 1);
  int k = 0;
  for (int warm = 0; warm < 20; ++warm) network.Step(k++, positions);
  std::vector<double> step_ms;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    network.Step(k++, positions);
    step_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["median_ms"] = tandem::Median(step_ms);
  state.counters["p95_ms"] = tandem::Quantile(step_ms, 0.95);
  state.counters["binaries"] = network.step_stats().back().binaries;
  int searched = 0;
  int by_flow = 0;
  for (const auto& s : network.step_stats()) {
    searched += s.branch_and_bound ? 1 : 0;
    by_flow += s.by_flow ? 1 : 0;
  }
  const auto steps = static_cast<double>(network.step_stats().size());
  state.counters["bnb_share"] = static_cast<double>(searched) / steps;
  state.counters["by_flow_share"] = static_cast<double>(by_flow) / steps;
}

BENCHMARK(BM_RpncStep)
    ->ArgNames({"vehicles", "H_net", "bad", "roomy"})
    ->ArgsProduct({{3, 5, 10, 20}, {5, 10, 20}, {0}, {0}})
    ->Args({3, 10, 1, 0})
    ->Args({5, 10, 1, 0})
    ->ArgsProduct({{3, 20, 50}, {10}, {0}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(200);
// 100 vehicles, 99 flows: fewer steps, each up to a tenth of a second.
BENCHMARK(BM_RpncStep)
    ->ArgNames({"vehicles", "H_net", "bad", "roomy"})
    ->ArgsProduct({{100}, {10}, {0}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(40);

}  // namespace

BENCHMARK_MAIN();
