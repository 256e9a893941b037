// The co-simulation on SUMO: the DMPC methods with R-PNC in the loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "scenario/scenario_loader.h"
#include "sim/compare.h"
#include "sim/run.h"
#include "test_support.h"

namespace tandem::sim {
namespace {

Scenario Load(const std::string& file) { return LoadScenario(testing::SourceDir() / "scenarios" / file); }

RunOptions Options(const std::filesystem::path& out, control::Method method) {
  RunOptions options;
  options.out_dir = out;
  options.method = method;
  options.show_progress = false;
  return options;
}

// The same assertions as on the model plant (issue: control realm).
TEST(Cosim, PaperScenarioOnSumoHasThePapersShape) {
  CompareOptions options;
  options.out_dir = testing::FreshDir("cosim_paper");
  options.show_progress = false;
  const auto results = RunComparison(Load("paper.yaml"), options);
  ASSERT_EQ(results.size(), control::AllMethods().size());
  ASSERT_EQ(results[0].method, "predicted");
  ASSERT_EQ(results[1].method, "worst-case");
  ASSERT_EQ(results[2].method, "zero-delay");
  ASSERT_EQ(results[3].method, "latest");
  ASSERT_EQ(results[4].method, "cacc");
  EXPECT_LE(results[0].total_cost(), 0.7 * results[1].total_cost());
  EXPECT_GE(results[0].vehicles[0].cost, results[1].vehicles[0].cost);
  EXPECT_LE(results[2].total_cost(), results[0].total_cost());
  const auto json = nlohmann::json::parse(testing::ReadFile(options.out_dir / "comparison.json"));
  EXPECT_EQ(json.at("plant"), "sumo");
  EXPECT_EQ(json.at("methods").size(), control::AllMethods().size());
  EXPECT_TRUE(json.contains("paper"));
}

class EveryScenario : public ::testing::TestWithParam<std::string> {};

// long_platoon.yaml collides under the paper's constant gap by design
// (docs/results.md "Long platoons"; String.* test the growth): it runs here
// with its documented extension, the 1 s time headway.
TEST_P(EveryScenario, HasNoCollisionUnderPredicted) {
  ScenarioLoadOptions load;
  if (GetParam() == "long_platoon.yaml") load.overrides.push_back({"control.time_headway_s", "1", "the test"});
  const Scenario scenario = LoadScenario(testing::SourceDir() / "scenarios" / GetParam(), load);
  const RunSummary summary =
      RunScenario(scenario, Options(testing::FreshDir("cosim_every_" + scenario.name), control::Method::kPredicted));
  EXPECT_TRUE(summary.completed);
  EXPECT_TRUE(summary.collisions.empty()) << summary.collisions.size() << " collisions";
}

INSTANTIATE_TEST_SUITE_P(Scenarios, EveryScenario, ::testing::ValuesIn(testing::RunnableScenarioFiles()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param.substr(0, param_info.param.find('.'));
                         });

// Every output of the run, less what measures wall-clock time.
std::map<std::string, std::string> DeterministicOutputs(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const char* name :
       {"steps.csv", "packets.csv", "hops.csv", "scenario.resolved.yaml", "run.sumocfg", "vehicles.rou.xml"}) {
    files[name] = testing::ReadFile(dir / name);
  }
  auto summary = nlohmann::json::parse(testing::ReadFile(dir / "summary.json"));
  summary.erase("timing");
  summary.erase("wall_s");
  summary.erase("real_time_factor");
  summary.erase("network_solve_ms");
  files["summary.json"] = summary.dump();
  // fcd.xml opens with SUMO's generated-on comment: compare from the data on.
  const std::string fcd = testing::ReadFile(dir / "fcd.xml");
  files["fcd.xml"] = fcd.substr(fcd.find("<fcd-export"));
  return files;
}

TEST(Cosim, TheSameSeedGivesByteIdenticalOutputs) {
  const Scenario scenario = Load("shared_cell.yaml");
  const auto a = testing::FreshDir("cosim_same_a");
  const auto b = testing::FreshDir("cosim_same_b");
  RunScenario(scenario, Options(a, control::Method::kPredicted));
  RunScenario(scenario, Options(b, control::Method::kPredicted));
  const auto first = DeterministicOutputs(a);
  const auto second = DeterministicOutputs(b);
  for (const auto& [name, content] : first) {
    EXPECT_FALSE(content.empty()) << name;
    EXPECT_EQ(content, second.at(name)) << name;
  }
}

// The key paths of a JSON document, objects followed down, arrays by
// their first element.
void KeyPaths(const nlohmann::json& json, const std::string& prefix, std::set<std::string>& paths) {
  if (json.is_object()) {
    for (auto it = json.begin(); it != json.end(); ++it) {
      paths.insert(prefix + it.key());
      KeyPaths(it.value(), prefix + it.key() + ".", paths);
    }
  } else if (json.is_array() && !json.empty()) {
    KeyPaths(json.front(), prefix + "[].", paths);
  }
}

// One summary.json schema: every method under both plants writes the same
// keys (values that do not apply are null), and so does tandem network.
TEST(Cosim, EveryMethodOnBothPlantsWritesTheSameSummaryKeys) {
  const Scenario scenario = Load("paper.yaml");
  std::map<std::string, std::set<std::string>> keys;
  for (const PlantKind plant : {PlantKind::kSumo, PlantKind::kModel}) {
    for (const control::Method method : control::AllMethods()) {
      const std::string run = PlantKindName(plant) + "_" + control::MethodName(method);
      RunOptions options = Options(testing::FreshDir("cosim_keys_" + run), method);
      options.plant = plant;
      RunScenario(scenario, options);
      const auto summary = nlohmann::json::parse(testing::ReadFile(options.out_dir / "summary.json"));
      // Where a network ran its blocks are filled, and null where none did.
      EXPECT_EQ(summary.at("network_packets").is_object(), control::UsesCell(method)) << run;
      EXPECT_EQ(summary.at("timing").at("dmpc_ms").is_object(), control::IsDmpc(method)) << run;
      EXPECT_EQ(summary.at("sumo").at("backend").is_string(), plant == PlantKind::kSumo) << run;
      std::set<std::string> paths;
      KeyPaths(summary, "", paths);
      // A null block has no inner keys: compare what every run fills.
      const std::vector<std::string> nullable = {"network_packets.", "network_schedule.",      "network_solve_ms.",
                                                 "timing.dmpc_ms.",  "timing.leader_dmpc_ms.", "timing.rpnc_ms."};
      std::erase_if(paths, [&](const std::string& p) {
        return std::any_of(nullable.begin(), nullable.end(), [&](const std::string& n) { return p.rfind(n, 0) == 0; });
      });
      keys[run] = paths;
    }
  }
  const auto& reference = keys.begin()->second;
  EXPECT_GT(reference.size(), 30u);
  for (const auto& [run, paths] : keys) EXPECT_EQ(paths, reference) << run;
}

// Where a realised information age exceeds what a follower planned with,
// the run continues, marks the row, and either stays within the box or
// counts the violation.
TEST(Cosim, ALatePredictionIsRecordedAndTheRunGoesOn) {
  const Scenario scenario = Load("ring.yaml");
  const auto out = testing::FreshDir("cosim_late");
  const RunSummary summary = RunScenario(scenario, Options(out, control::Method::kPredicted));
  EXPECT_TRUE(summary.completed);
  ASSERT_GT(summary.prediction_failures, 0) << "the ring's cell produces late arrivals";
  const auto rows = testing::ReadCsv(out / "steps.csv");
  int marked = 0;
  int outside = 0;
  for (const auto& row : rows) {
    if (row.at("prediction_failed") == "1") ++marked;
    if (!row.at("gap_m").empty() &&
        std::abs(std::stod(row.at("gap_error_m"))) > scenario.control.relative_state_bounds.position_m + 1e-6) {
      ++outside;
    }
  }
  EXPECT_EQ(marked, summary.prediction_failures);
  EXPECT_LE(outside, summary.bound_violations) << "every step outside the box is counted";
}

}  // namespace
}  // namespace tandem::sim
