// One follower's DMPC step (docs/method.md 2.5): stage 1, stage 2 and both, per
// QP backend, over horizon H = 5, 10, 20 and information age d = 0..4.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "control/dmpc.h"
#include "control/safety_brake.h"
#include "core/stats.h"

namespace {

using namespace tandem::control;

FollowerInputs Problem(const DmpcParams& p, int age) {
  FollowerInputs in;
  in.k = 30;
  in.position_m = 500.0;
  in.speed_mps = 25.0;
  const int h = p.horizon_steps;
  in.predecessor.sent_step = in.k - age;
  in.predecessor.speed_mps = 25.5;
  in.predecessor.position_m = 500.0 + 5.0 + p.desired_gap_m + 1.0 - 25.5 * age * p.step_length_s;
  for (int m = 0; m < h; ++m) {
    in.predecessor.plan.push_back(m == 0 ? 0.5 : 1.0);
    in.predecessor.box.push_back(m == 0 ? 0.0 : 1.0);
  }
  in.ages.assign(static_cast<std::size_t>(h), age);
  in.has_follower = true;
  in.tau_out_steps = 1;
  Message previous;
  previous.sent_step = in.k - 1;
  previous.plan.assign(static_cast<std::size_t>(h), 0.5);
  previous.box.assign(static_cast<std::size_t>(h), 3.0);
  previous.box[0] = 0.0;
  in.own_previous = previous;
  return in;
}

void BM_FollowerStep(benchmark::State& state, QpBackend backend) {
  DmpcParams p;
  p.horizon_steps = static_cast<int>(state.range(0));
  const int age = static_cast<int>(state.range(1));
  const auto solver = MakeQpSolver(backend);
  const FollowerInputs in = Problem(p, age);
  std::vector<double> stage1, stage2, both;
  int solved = 0;
  for (auto _ : state) {
    const DmpcDecision d = SolveFollower(p, in, *solver);
    stage1.push_back(d.stage1_ms);
    stage2.push_back(d.stage2_ms);
    both.push_back(d.stage1_ms + d.stage2_ms);
    solved += d.stage1 == StageStatus::kSolved && d.stage2 == StageStatus::kSolved ? 1 : 0;
  }
  state.counters["stage1_ms"] = tandem::Median(stage1);
  state.counters["stage2_ms"] = tandem::Median(stage2);
  state.counters["both_median_ms"] = tandem::Median(both);
  state.counters["both_p95_ms"] = tandem::Quantile(both, 0.95);
  state.counters["solved_share"] = static_cast<double>(solved) / static_cast<double>(both.size());
}

// The fallback path (docs/method.md 2.5a): the predecessor 25 m further
// ahead than the relative-state box allows, so the hard stage 1 is
// infeasible and the soft re-solve decides, with most of its constraints
// active (the case the dense factors keep the whole Q for, docs/control.md).
void BM_SoftFallback(benchmark::State& state, QpBackend backend) {
  DmpcParams p;
  p.horizon_steps = static_cast<int>(state.range(0));
  const auto solver = MakeQpSolver(backend);
  FollowerInputs in = Problem(p, 2);
  in.predecessor.position_m += 25.0;
  std::vector<double> both;
  int soft = 0;
  for (auto _ : state) {
    const DmpcDecision d = SolveFollower(p, in, *solver);
    both.push_back(d.stage1_ms + d.stage2_ms);
    soft += d.stage1 == StageStatus::kFallbackSoft ? 1 : 0;
  }
  state.counters["both_median_ms"] = tandem::Median(both);
  state.counters["both_p95_ms"] = tandem::Quantile(both, 0.95);
  state.counters["soft_share"] = static_cast<double>(soft) / static_cast<double>(both.size());
}

// The safety brake's check (docs/method.md 2.6b), per follower-step: a
// follower at 25 m/s 10 m behind its predecessor, whose newest message is
// two steps old. range(0) 0: the plan keeps the margin (one check); 1: the
// predecessor brakes at -3 with nothing promised and the brake bisects.
void BM_SafetyBrake(benchmark::State& state) {
  const bool braking = state.range(0) == 1;
  Message promise;
  promise.sent_step = 28;
  promise.plan = {0.0, 0.5, 0.5, 0.5, 0.5};
  promise.box = {0.0, 1.0, 1.0, 1.0, 1.0};
  if (braking) promise.sent_step = 10;  // long past its horizon
  const double seen = braking ? -3.0 : 0.5;
  SafetyView view{10.0, 25.0, braking ? 23.0 : 25.0, PredecessorLowestInputs(promise, 30, seen, -4.0, false)};
  const SafetyBrakeParams params;
  int acted = 0;
  for (auto _ : state) {
    const auto braked = SafetyBrake(view, 1.0, params);
    acted += braked ? 1 : 0;
    benchmark::DoNotOptimize(braked);
  }
  state.counters["acted_share"] = static_cast<double>(acted) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SafetyBrake)->Arg(0)->Arg(1)->ArgName("braking")->Unit(benchmark::kMicrosecond);

// Iterations per horizon: enough steps for a steady median where a step is
// short, few where it is long.
void Register(const char* name, QpBackend backend, const std::vector<int64_t>& ages,
              const std::vector<std::pair<int64_t, int64_t>>& horizons_and_iterations) {
  for (const auto& [h, iterations] : horizons_and_iterations) {
    for (const int64_t d : ages) {
      benchmark::RegisterBenchmark(name, BM_FollowerStep, backend)
          ->Args({h, d})
          ->ArgNames({"H", "d"})
          ->Unit(benchmark::kMillisecond)
          ->Iterations(iterations);
    }
  }
}

const bool registered = [] {
  Register("BM_FollowerStep/clp", QpBackend::kClp, {0, 1, 2, 3, 4}, {{5, 300}, {10, 50}, {20, 3}});
  Register("BM_FollowerStep/dense", QpBackend::kDense, {0, 1, 2, 3, 4}, {{5, 2000}, {10, 500}, {20, 50}});
  Register("BM_FollowerStep/ipopt", QpBackend::kIpopt, {0, 2, 4}, {{5, 10}, {10, 10}, {20, 10}});
  for (const auto& [h, iterations] : std::vector<std::pair<int64_t, int64_t>>{{5, 500}, {10, 50}, {20, 10}}) {
    benchmark::RegisterBenchmark("BM_SoftFallback/dense", BM_SoftFallback, QpBackend::kDense)
        ->Arg(h)
        ->ArgName("H")
        ->Unit(benchmark::kMillisecond)
        ->Iterations(iterations);
  }
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
