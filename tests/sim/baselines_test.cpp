// The CACC baselines over the scenario's network, and the actuator lag
// (docs/method.md 2.6, docs/scenario.md), on SUMO.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "scenario/scenario_loader.h"
#include "sim/compare.h"
#include "sim/run.h"
#include "test_support.h"

namespace tandem::sim {
namespace {

Scenario Load(const std::string& file) { return LoadScenario(testing::SourceDir() / "scenarios" / file); }

// cacc over the bad cell pays for its losses and delays: it costs more than
// over Plexe's ideal network, and its beacons are packets of the cell.
TEST(Baselines, CaccOverABadCellPaysForItsNetwork) {
  CompareOptions options;
  options.out_dir = testing::FreshDir("baselines_bad_cell");
  options.show_progress = false;
  options.methods = {control::Method::kCacc, control::Method::kCaccIdeal, control::Method::kPloeg,
                     control::Method::kPloegIdeal};
  const auto results = RunComparison(Load("bad_cell.yaml"), options);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_GT(results[0].total_cost(), results[1].total_cost()) << "cacc against cacc-ideal";
  EXPECT_GT(results[2].total_cost(), results[3].total_cost()) << "ploeg against ploeg-ideal";
  const auto packets = testing::ReadCsv(options.out_dir / "cacc" / "packets.csv");
  std::set<std::string> flows;
  int late = 0;
  for (const auto& p : packets) {
    flows.insert(p.at("flow"));
    if (!p.at("delay_steps").empty() && std::stoi(p.at("delay_steps")) > 1) ++late;
  }
  EXPECT_EQ(flows, (std::set<std::string>{"c1->c2", "c2->c3"}));
  EXPECT_GT(late, 0);
  EXPECT_FALSE(std::filesystem::exists(options.out_dir / "cacc-ideal" / "packets.csv"))
      << "the ideal network is no cell";
  const auto rows = testing::ReadCsv(options.out_dir / "cacc" / "steps.csv");
  int stale = 0;
  for (const auto& row : rows) {
    if (!row.at("info_age_used_steps").empty() && std::stoi(row.at("info_age_used_steps")) > 1) ++stale;
  }
  EXPECT_GT(stale, 0) << "followers use beacons older than a step";
}

// A first-order actuator lag changes every method's result, and the applied
// acceleration follows the command with alpha = T / (tau + T).
TEST(Baselines, AnActuatorLagActsOnEveryMethod) {
  const Scenario scenario = Load("paper.yaml");
  Scenario lagged = scenario;
  lagged.vehicle.actuator_lag_s = 0.5;
  for (const control::Method method : {control::Method::kPredicted, control::Method::kCaccIdeal}) {
    RunOptions options;
    options.method = method;
    options.show_progress = false;
    options.out_dir = testing::FreshDir("lag_none_" + control::MethodName(method));
    const RunSummary exact = RunScenario(scenario, options);
    options.out_dir = testing::FreshDir("lag_half_" + control::MethodName(method));
    const RunSummary slow = RunScenario(lagged, options);
    EXPECT_NE(slow.total_cost(), exact.total_cost()) << control::MethodName(method);
    if (method != control::Method::kCaccIdeal) continue;
    // The leader follows its reference, which steps to 1.5 at k = 10.
    const auto rows = testing::ReadCsv(options.out_dir / "steps.csv");
    std::vector<double> leader;
    for (const auto& row : rows) {
      if (row.at("vehicle") == "cps1") leader.push_back(std::stod(row.at("accel_mps2")));
    }
    const double alpha = 0.3 / (0.5 + 0.3);
    EXPECT_EQ(leader[9], 0.0);
    EXPECT_NEAR(leader[10], alpha * 1.5, 1e-12);
    EXPECT_NEAR(leader[11], alpha * 1.5 + (1 - alpha) * leader[10], 1e-12);
  }
}

}  // namespace
}  // namespace tandem::sim

namespace tandem::sim {
namespace {

// The tau_bar contract (docs/method.md 1.6): a breach is a follower-step
// whose newest information is older than its flow's guarantee. It is the
// same count for every method on one cell, and worst-case sees it as its
// prediction failures.
TEST(Baselines, TauBarBreachesAreCountedAlikeForEveryMethod) {
  CompareOptions options;
  options.out_dir = testing::FreshDir("baselines_tau_bar");
  options.show_progress = false;
  options.methods = {control::Method::kPredicted, control::Method::kWorstCase, control::Method::kLatest};
  const auto results = RunComparison(Load("bad_cell.yaml"), options);
  int breaches = 0;
  for (const auto& [flow, count] : results[1].tau_bar_exceeded) breaches += count;
  EXPECT_GT(breaches, 0);
  EXPECT_EQ(breaches, results[1].prediction_failures);
  EXPECT_EQ(results[0].tau_bar_exceeded, results[1].tau_bar_exceeded);
  EXPECT_EQ(results[2].tau_bar_exceeded, results[1].tau_bar_exceeded);
}

}  // namespace
}  // namespace tandem::sim

namespace tandem::sim {
namespace {

RunSummary RunWith(const Scenario& scenario, control::Method method, const std::string& name) {
  RunOptions options;
  options.method = method;
  options.show_progress = false;
  options.out_dir = testing::FreshDir(name);
  return RunScenario(scenario, options);
}

// tight_box.yaml is where the robust rows bind: there the disturbance
// feedback changes the result; on paper.yaml (a box of +-10 m) it changes
// nothing (docs/results.md).
TEST(Baselines, TheDisturbanceFeedbackMattersWhereTheBoxBinds) {
  Scenario tight = Load("tight_box.yaml");
  Scenario tight_without = tight;
  tight_without.control.disturbance_feedback = false;
  const RunSummary with = RunWith(tight, control::Method::kWorstCase, "feedback_tight_on");
  const RunSummary without = RunWith(tight_without, control::Method::kWorstCase, "feedback_tight_off");
  EXPECT_GT(with.fallbacks, 0) << "the robust rows bind";
  EXPECT_GT(without.total_cost(), 1.5 * with.total_cost());
  EXPECT_GT(without.fallbacks, with.fallbacks);

  Scenario paper = Load("paper.yaml");
  Scenario paper_without = paper;
  paper_without.control.disturbance_feedback = false;
  const RunSummary loose = RunWith(paper, control::Method::kWorstCase, "feedback_paper_on");
  const RunSummary loose_without = RunWith(paper_without, control::Method::kWorstCase, "feedback_paper_off");
  EXPECT_EQ(loose.fallbacks, 0);
  EXPECT_NEAR(loose_without.total_cost(), loose.total_cost(), 1e-6);
}

}  // namespace
}  // namespace tandem::sim
