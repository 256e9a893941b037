// `--set PATH=VALUE` and a campaign's grid values: put into the scenario's
// YAML tree before it is read, validated like the file, and blamed on the
// override when wrong.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.h"
#include "scenario/scenario_loader.h"

namespace tandem {
namespace {

const std::filesystem::path kPaper = std::filesystem::path(TANDEM_SOURCE_DIR) / "scenarios/paper.yaml";

Scenario LoadWith(const std::vector<std::string>& sets) {
  ScenarioLoadOptions options;
  for (const std::string& set : sets) options.overrides.push_back(ParseSetFlag(set));
  return LoadScenario(kPaper, options);
}

std::string ErrorWith(const std::vector<std::string>& sets) {
  try {
    LoadWith(sets);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

TEST(ScenarioOverride, ReplacesAFieldTheFileGives) {
  const Scenario plain = LoadScenario(kPaper);
  const Scenario changed = LoadWith({"control.weights.input=1", "seed=7"});
  EXPECT_DOUBLE_EQ(changed.control.weights.input, 1.0);
  EXPECT_NE(plain.control.weights.input, 1.0);
  EXPECT_EQ(changed.seed, 7u);
  EXPECT_EQ(changed.steps, plain.steps);
}

TEST(ScenarioOverride, ReachesIntoListsByIndexEitherWay) {
  EXPECT_DOUBLE_EQ(LoadWith({"platoons[0].vehicles[1].length_m=4.5"}).platoons[0].vehicles[1].length_m, 4.5);
  EXPECT_DOUBLE_EQ(LoadWith({"platoons.0.vehicles.2.length_m=3.5"}).platoons[0].vehicles[2].length_m, 3.5);
}

TEST(ScenarioOverride, AddsAKeyTheFileLeftToItsDefault) {
  EXPECT_FALSE(LoadWith({"control.disturbance_feedback=false"}).control.disturbance_feedback);
}

// The time-headway extension spaces the default initial positions by its
// gap; where that puts a vehicle off the route's start, the error says the
// position was a default, and which.
TEST(ScenarioOverride, ATimeHeadwaySpacesTheDefaultPositionsAndSaysSoWhenTheyDoNotFit) {
  const Scenario spaced = LoadWith({"control.time_headway_s=0.5"});
  const auto& v = spaced.platoons[0].vehicles;
  EXPECT_NEAR(v[0].initial_position_m - v[0].length_m - v[1].initial_position_m,
              spaced.control.desired_gap_m + 0.5 * v[1].initial_speed_mps, 1e-9);
  const std::string error = ErrorWith({"control.time_headway_s=20"});
  EXPECT_NE(error.find("position_m"), std::string::npos) << error;
  EXPECT_NE(error.find("unset, it defaults to"), std::string::npos) << error;
  EXPECT_NE(error.find("leader_position_m"), std::string::npos) << error;
}

TEST(ScenarioOverride, LaterOverridesWin) {
  EXPECT_DOUBLE_EQ(LoadWith({"control.weights.input=1", "control.weights.input=0.5"}).control.weights.input, 0.5);
}

TEST(ScenarioOverride, ABadValueNamesTheOverrideNotTheFileLine) {
  const std::string message = ErrorWith({"control.weights.input=abc"});
  EXPECT_EQ(message,
            "--set control.weights.input=abc: field 'control.weights.input' has value 'abc'; expected a number");
}

TEST(ScenarioOverride, AnUnknownKeyIsRefusedAndBlamedOnTheOverride) {
  const std::string message = ErrorWith({"control.weightz.input=1"});
  EXPECT_EQ(message.rfind("--set control.weightz.input=1: field 'control.weightz' has value (unknown key)", 0), 0u)
      << message;
}

TEST(ScenarioOverride, APathThatCannotExistIsRefused) {
  EXPECT_NE(ErrorWith({"platoons[3].lane=1"}).find("'platoons[3]' does not exist (the list has 1 items)"),
            std::string::npos);
  EXPECT_NE(ErrorWith({"seed.x=1"}).find("'seed' is not a mapping"), std::string::npos);
  EXPECT_NE(ErrorWith({"platoons[0]x=1"}).find("has text right after ]"), std::string::npos);
  EXPECT_NE(ErrorWith({"control..input=1"}).find("has an empty key"), std::string::npos);
}

TEST(ScenarioOverride, AFlagWithoutEqualsIsRefused) {
  EXPECT_THROW(ParseSetFlag("control.weights.input"), InputError);
  EXPECT_THROW(ParseSetFlag("=1"), InputError);
  EXPECT_NE(ErrorWith({"seed="}).find("no value for 'seed'"), std::string::npos);
}

TEST(ScenarioOverride, ChecksThatDependOnTheChangedValueStillRun) {
  // References in the file must lie before 'steps': a shorter run is refused.
  EXPECT_NE(ErrorWith({"steps=10"}).find("references[0].steps[0].step"), std::string::npos);
}

}  // namespace
}  // namespace tandem
