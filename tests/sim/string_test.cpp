// String behaviour down a platoon (docs/method.md 2.4a, docs/results.md
// "Long platoons"), on SUMO: the first 20 vehicles of long_platoon.yaml.
#include <gtest/gtest.h>

#include <algorithm>

#include "scenario/scenario_loader.h"
#include "sim/run.h"
#include "test_support.h"

namespace tandem::sim {
namespace {

constexpr std::size_t kVehicles = 20;

RunSummary RunFirstTwenty(double time_headway_s, const std::string& name) {
  ScenarioLoadOptions load;
  load.overrides.push_back({"control.time_headway_s", std::to_string(time_headway_s), "the test"});
  Scenario scenario = LoadScenario(testing::SourceDir() / "scenarios" / "long_platoon.yaml", load);
  scenario.platoons.front().vehicles.resize(kVehicles);
  scenario.network.flows.resize(kVehicles - 1);  // the default chain, predecessor to follower
  RunOptions options;
  options.method = control::Method::kPredicted;
  options.show_progress = false;
  options.out_dir = testing::FreshDir(name);
  return RunScenario(scenario, options);
}

double PeakError(const RunSummary& run, std::size_t vehicle) {
  return run.vehicles.at(vehicle).max_abs_spacing_error_m;
}

// The paper's constant gap: a spacing error grows down the string.
TEST(String, UnderAConstantGapErrorsGrowDownThePlatoon) {
  const RunSummary run = RunFirstTwenty(0.0, "string_constant_gap");
  ASSERT_TRUE(run.completed);
  double tail = 0.0;
  for (std::size_t v = kVehicles / 2; v < kVehicles; ++v) tail = std::max(tail, PeakError(run, v));
  EXPECT_GT(tail, 10.0 * PeakError(run, 1)) << "the second half's largest peak against the first follower's";
}

// A 1 s headway: errors shrink down the string, and nothing collides or falls back.
TEST(String, UnderATimeHeadwayErrorsShrinkDownThePlatoon) {
  const RunSummary run = RunFirstTwenty(1.0, "string_headway");
  ASSERT_TRUE(run.completed);
  EXPECT_EQ(run.collisions.size(), 0u);
  EXPECT_EQ(run.fallbacks, 0);
  for (std::size_t v = kVehicles / 2; v < kVehicles; ++v) EXPECT_LT(PeakError(run, v), PeakError(run, 1)) << v;
  EXPECT_LT(PeakError(run, kVehicles - 1), 0.1 * PeakError(run, 1));
}

}  // namespace
}  // namespace tandem::sim
