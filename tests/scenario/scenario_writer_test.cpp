// scenario.resolved.yaml: every field spelled out, and loading it gives the
// same scenario; the sumo section's pass-through fields and their errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "scenario/scenario_loader.h"
#include "scenario/scenario_writer.h"
#include "test_support.h"

namespace tandem {
namespace {

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".yaml");
}

std::string ResolvedThroughAFile(const Scenario& scenario, const std::string& name) {
  const auto file = TempFile(name);
  std::ofstream(file) << ResolvedScenarioYaml(scenario);
  const std::string again = ResolvedScenarioYaml(LoadScenario(file));
  std::filesystem::remove(file);
  return again;
}

TEST(ResolvedScenario, EveryShippedScenarioReadsBackAsItself) {
  for (const std::string& name : testing::ShippedScenarioFiles()) {
    const std::filesystem::path file = testing::SourceDir() / "scenarios" / name;
    const Scenario scenario = LoadScenario(file);
    const std::string resolved = ResolvedScenarioYaml(scenario);
    EXPECT_EQ(ResolvedThroughAFile(scenario, "resolved_" + file.stem().string()), resolved) << file;
    // Defaults are spelled out, so the file needs no knowledge of them.
    for (const char* field : {"horizon_steps:", "terminal_scale:", "tau_bar_steps:", "p_success_good:", "kp:",
                              "actuator_lag_s:", "flows:"}) {
      EXPECT_NE(resolved.find(field), std::string::npos) << file << " lacks " << field;
    }
  }
}

TEST(ResolvedScenario, CarriesOverridesAndTheSeed) {
  ScenarioLoadOptions options;
  options.overrides.push_back(ParseSetFlag("control.weights.input=0.25"));
  Scenario scenario = LoadScenario(testing::SourceDir() / "scenarios" / "paper.yaml", options);
  scenario.seed = 42;
  const std::string resolved = ResolvedThroughAFile(scenario, "resolved_override");
  EXPECT_NE(resolved.find("input: 0.25"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("seed: 42"), std::string::npos) << resolved;
}

// paper.yaml with `sets` applied as --set flags.
Scenario PaperWith(const std::vector<std::string>& sets) {
  ScenarioLoadOptions options;
  for (const std::string& set : sets) options.overrides.push_back(ParseSetFlag(set));
  return LoadScenario(testing::SourceDir() / "scenarios" / "paper.yaml", options);
}

TEST(ResolvedScenario, CarriesTheHeldPlanSwitches) {
  const Scenario scenario = PaperWith({"control.beyond_horizon=hold", "control.codesign.hold_beyond_horizon=false"});
  EXPECT_EQ(scenario.control.beyond_horizon, BeyondHorizon::kHold);
  EXPECT_FALSE(scenario.control.codesign.hold_beyond_horizon);
  const std::string resolved = ResolvedThroughAFile(scenario, "resolved_held");
  EXPECT_NE(resolved.find("beyond_horizon: \"hold\""), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("hold_beyond_horizon: false"), std::string::npos) << resolved;
}

TEST(ResolvedScenario, CarriesTheSafetyBrakes) {
  const Scenario scenario = PaperWith({"control.safety_brake=sound", "control.codesign.safety_brake=off"});
  EXPECT_EQ(scenario.control.safety_brake, SafetyBrake::kSound);
  EXPECT_EQ(scenario.control.codesign.safety_brake, SafetyBrake::kOff);
  const std::string resolved = ResolvedThroughAFile(scenario, "resolved_brakes");
  EXPECT_NE(resolved.find("safety_brake: \"sound\""), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("safety_brake: \"off\""), std::string::npos) << resolved;
  const Scenario defaults = PaperWith({});
  EXPECT_EQ(defaults.control.safety_brake, SafetyBrake::kOff) << "the paper's methods brake by nothing";
  EXPECT_EQ(defaults.control.codesign.safety_brake, SafetyBrake::kSound);
  EXPECT_TRUE(defaults.control.codesign.measure_predecessor);
  EXPECT_NE(ResolvedThroughAFile(defaults, "resolved_radar").find("measure_predecessor: true"), std::string::npos);
  EXPECT_FALSE(PaperWith({"control.codesign.measure_predecessor=false"}).control.codesign.measure_predecessor);
}

class SumoSection : public ::testing::Test {
 protected:
  // The quickstart scenario with its sumo section's extra lines.
  std::string Scenario(const std::string& sumo_lines, const std::string& platoon_lines = "") {
    const std::string source = testing::SourceDir().string();
    return "name: s\nseed: 1\nsteps: 20\nstep_length_s: 0.3\n"
           "sumo:\n  network: " +
           source + "/sumo_networks/highway/highway.net.xml\n  route: [hw]\n" + sumo_lines +
           "platoons:\n  - id: p\n    leader_position_m: 100\n" + platoon_lines +
           "    vehicles: [{id: a}, {id: b}]\n"
           "network:\n  base_stations: [{id: bs, x_m: 100, y_m: 30}]\n";
  }
  std::string ErrorFor(const std::string& text) {
    std::ofstream(file_) << text;
    try {
      LoadScenario(file_);
    } catch (const InputError& error) {
      return error.what();
    }
    ADD_FAILURE() << "expected an InputError for:\n" << text;
    return "";
  }
  void TearDown() override { std::filesystem::remove(file_); }
  std::filesystem::path file_ = TempFile("sumo_section");
};

TEST_F(SumoSection, AnOptionTandemSetsIsRefusedWithTheReason) {
  const std::string error =
      ErrorFor(Scenario("  extra_args: [\"--lateral-resolution\", \"0.8\", \"--step-length=1\"]\n"));
  EXPECT_NE(error.find("sumo.extra_args"), std::string::npos) << error;
  EXPECT_NE(error.find("--step-length=1"), std::string::npos) << error;
  EXPECT_NE(error.find("step_length_s"), std::string::npos) << "the reason: " << error;
}

TEST_F(SumoSection, ExtraArgsMustStartWithAnOption) {
  const std::string error = ErrorFor(Scenario("  extra_args: [\"0.8\"]\n"));
  EXPECT_NE(error.find("SUMO options"), std::string::npos) << error;
}

TEST_F(SumoSection, AMissingAdditionalFileIsNamed) {
  const std::string error = ErrorFor(Scenario("  additional_files: [no_such_types.add.xml]\n"));
  EXPECT_NE(error.find("sumo.additional_files"), std::string::npos) << error;
  EXPECT_NE(error.find("no_such_types.add.xml"), std::string::npos) << error;
}

TEST_F(SumoSection, APlatoonsOwnRouteIsCheckedAgainstTheNetwork) {
  const std::string error = ErrorFor(Scenario("", "    route: [hw, nowhere]\n"));
  EXPECT_NE(error.find("platoons[0].route"), std::string::npos) << error;
  EXPECT_NE(error.find("'nowhere' is not an edge"), std::string::npos) << error;
}

TEST_F(SumoSection, PassThroughFieldsAreRead) {
  std::ofstream(file_) << Scenario(
      "  extra_args: [\"--lateral-resolution\", \"0.8\"]\n  outputs: {tripinfo: true, emission: true}\n",
      "    route: [hw]\n");
  const tandem::Scenario scenario = LoadScenario(file_);
  EXPECT_EQ(scenario.sumo.extra_args, (std::vector<std::string>{"--lateral-resolution", "0.8"}));
  EXPECT_TRUE(scenario.sumo.outputs.tripinfo);
  EXPECT_TRUE(scenario.sumo.outputs.emission);
  EXPECT_EQ(scenario.platoons.front().route_edges, (std::vector<std::string>{"hw"}));
}

}  // namespace
}  // namespace tandem
