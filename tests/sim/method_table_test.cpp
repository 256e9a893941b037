// The method table (control/method.cpp) walked row by row: every method has
// a name and a description, parses back, and runs on both plants through
// the network its row names.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "control/method.h"
#include "scenario/scenario_loader.h"
#include "sim/run.h"
#include "test_support.h"

namespace tandem::sim {
namespace {

TEST(MethodTable, EveryMethodHasANameADescriptionAndParsesBack) {
  std::set<std::string> names;
  ASSERT_EQ(control::MethodTable().size(), control::AllMethods().size());
  for (const control::MethodSpec& spec : control::MethodTable()) {
    const std::string name(spec.name);
    EXPECT_FALSE(name.empty());
    EXPECT_FALSE(spec.description.empty()) << name;
    EXPECT_TRUE(names.insert(name).second) << name << " is named twice";
    ASSERT_TRUE(control::ParseMethod(name).has_value()) << name;
    EXPECT_EQ(*control::ParseMethod(name), spec.method);
    EXPECT_EQ(&control::SpecOf(spec.method), &spec);
    // Stage 2 is the DMPC's, and a DMPC plans with messages, a CACC with beacons.
    const bool dmpc = spec.controller == control::Controller::kDmpc;
    if (!dmpc) {
      EXPECT_FALSE(spec.runs_stage2) << name;
    }
    const bool beacons = spec.information == control::Information::kNewestBeacon ||
                         spec.information == control::Information::kPlexeIdeal;
    if (dmpc) {
      EXPECT_FALSE(beacons) << name;
    }
  }
  EXPECT_FALSE(control::ParseMethod("no-such-method").has_value());
}

class EveryMethod : public ::testing::TestWithParam<std::tuple<control::Method, PlantKind>> {};

TEST_P(EveryMethod, RunsOnItsNetworkAndRecordsWhatItsRowSays) {
  const auto [method, plant] = GetParam();
  const control::MethodSpec& spec = control::SpecOf(method);
  Scenario scenario = LoadScenario(testing::SourceDir() / "scenarios" / "paper.yaml");
  scenario.steps = 20;
  RunOptions options;
  options.method = method;
  options.plant = plant;
  options.show_progress = false;
  options.out_dir = testing::FreshDir("method_table_" + std::string(spec.name) + "_" + PlantKindName(plant));
  const RunSummary summary = RunScenario(scenario, options);
  EXPECT_TRUE(summary.completed);
  EXPECT_EQ(summary.steps_done, 20);
  EXPECT_EQ(summary.method, spec.name);
  EXPECT_TRUE(summary.collisions.empty());
  const auto json = nlohmann::json::parse(testing::ReadFile(options.out_dir / "summary.json"));
  EXPECT_EQ(json.at("network_packets").is_object(), control::UsesCell(method));
  EXPECT_EQ(std::filesystem::exists(options.out_dir / "packets.csv"), control::UsesCell(method));
  EXPECT_EQ(json.at("timing").at("dmpc_ms").is_object(), spec.controller == control::Controller::kDmpc);
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod,
                         ::testing::Combine(::testing::ValuesIn(control::AllMethods()),
                                            ::testing::Values(PlantKind::kSumo, PlantKind::kModel)),
                         [](const auto& param_info) {
                           std::string name = control::MethodName(std::get<0>(param_info.param)) + "_" +
                                              PlantKindName(std::get<1>(param_info.param));
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace tandem::sim
