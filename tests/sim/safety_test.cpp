// The safety brake (docs/method.md 2.6b) in closed loop on SUMO: where a
// follower in a long outage would hit its predecessor it brakes instead,
// and where nothing is at risk it never acts.
#include <gtest/gtest.h>

#include <string>

#include "scenario/scenario_loader.h"
#include "sim/run.h"
#include "test_support.h"

namespace tandem::sim {
namespace {

Scenario Load(const std::string& file) { return LoadScenario(testing::SourceDir() / "scenarios" / file); }

RunSummary RunCodesign(const Scenario& scenario, const std::filesystem::path& out) {
  RunOptions options;
  options.method = control::Method::kCodesign;
  options.show_progress = false;
  options.out_dir = out;
  return RunScenario(scenario, options);
}

// shared_cell.yaml on the fourth cell of codesign_shared_cell.yaml, r = 0.01,
// seed 3, under codesign as it was before its followers measured their
// predecessor (the likely commitment, the estimate from the message, the
// emergency reading): without the brake a follower that has heard nothing
// for several steps runs into its braking predecessor (docs/results.md).
TEST(SafetyBrakeRun, OnTheContendedCellItTurnsACollisionIntoABrake) {
  Scenario scenario = Load("shared_cell.yaml");
  scenario.control.codesign.commitment = CodesignConfig::Commitment::kLikely;
  scenario.control.codesign.measure_predecessor = false;
  scenario.control.codesign.safety_brake = SafetyBrake::kEmergency;
  scenario.network.channel.p_success_good = 0.95;
  scenario.network.channel.p_success_bad = 0.30;
  scenario.network.channel.p_good_to_bad = 0.05;
  scenario.network.channel.p_bad_to_good = 0.20;
  scenario.control.weights.input = 0.01;
  scenario.seed = 3;
  Scenario unbraked = scenario;
  unbraked.control.codesign.safety_brake = SafetyBrake::kOff;
  const RunSummary without = RunCodesign(unbraked, testing::FreshDir("safety_off"));
  EXPECT_GE(without.collisions.size(), 1u);
  EXPECT_EQ(without.safety_brakes, 0);
  const std::filesystem::path out = testing::FreshDir("safety_on");
  const RunSummary with = RunCodesign(scenario, out);
  EXPECT_EQ(with.collisions.size(), 0u);
  EXPECT_GT(with.safety_brakes, 0);
  EXPECT_LT(with.total_cost(), without.total_cost());
  int braked = 0;
  for (const auto& row : testing::ReadCsv(out / "steps.csv")) {
    if (row.at("safety_braked") == "1") ++braked;
    if (row.at("vehicle") == "a1" || row.at("vehicle") == "b1") {
      EXPECT_EQ(row.at("safety_braked"), "") << "a leader has no predecessor to brake for";
    }
  }
  EXPECT_EQ(braked, with.safety_brakes) << "steps.csv marks each follower-step the brake lowered";
}

// On the paper's own scenario nothing is at risk: the brake never acts, so
// codesign's result is the one without it, to the bit.
TEST(SafetyBrakeRun, OnThePapersScenarioItNeverActs) {
  const Scenario scenario = Load("paper.yaml");
  Scenario unbraked = scenario;
  unbraked.control.codesign.safety_brake = SafetyBrake::kOff;
  const RunSummary with = RunCodesign(scenario, testing::FreshDir("safety_paper_on"));
  const RunSummary without = RunCodesign(unbraked, testing::FreshDir("safety_paper_off"));
  EXPECT_EQ(with.safety_brakes, 0);
  EXPECT_EQ(with.total_cost(), without.total_cost());
}

}  // namespace
}  // namespace tandem::sim
