#include "scenario/scenario_loader.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <regex>
#include <string>

#include "core/errors.h"

namespace tandem {
namespace {

const std::string kNetwork = std::string(TANDEM_SOURCE_DIR) + "/sumo_networks/highway/highway.net.xml";

// A valid scenario; tests replace one line to make it invalid.
std::string ValidText() {
  return "name: unit\n"          // line 1
         "seed: 3\n"             // line 2
         "steps: 50\n"           // line 3
         "step_length_s: 0.3\n"  // line 4
         "sumo:\n"               // line 5
         "  network: " +
         kNetwork +
         "\n"                                                          // line 6
         "  route: [hw]\n"                                             // line 7
         "platoons:\n"                                                 // line 8
         "  - id: p1\n"                                                // line 9
         "    vehicles:\n"                                             // line 10
         "      - id: v1\n"                                            // line 11
         "      - id: v2\n"                                            // line 12
         "        length_m: 4\n"                                       // line 13
         "      - id: v3\n"                                            // line 14
         "references:\n"                                               // line 15
         "  - vehicle: v1\n"                                           // line 16
         "    steps:\n"                                                // line 17
         "      - {step: 10, accel_mps2: 1.5}\n"                       // line 18
         "control:\n"                                                  // line 19
         "  desired_gap_m: 8\n"                                        // line 20
         "  weights: {position: 1, speed: 1, input: 0.1}\n"            // line 21
         "network:\n"                                                  // line 22
         "  phi: 0.99\n"                                               // line 23
         "  base_stations: [{id: bs1, x_m: 500, y_m: 30}]\n"           // line 24
         "  forced_delays:\n"                                          // line 25
         "    - {from: v1, to: v2, sent_step: 10, delay_steps: 4}\n";  // line 26
}

class ScenarioFile : public ::testing::Test {
 protected:
  std::filesystem::path Write(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("tandem_scenario_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()) + ".yaml");
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::filesystem::remove(path_); }

  // Loads `text`, expects an InputError, and returns its message.
  std::string ErrorFor(const std::string& text) {
    const auto path = Write(text);
    try {
      LoadScenario(path);
    } catch (const InputError& error) {
      return error.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return "";
  }

  static std::string Replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }

  std::filesystem::path path_;
};

TEST_F(ScenarioFile, LoadsAValidFileWithItsDefaults) {
  const Scenario s = LoadScenario(Write(ValidText()));
  EXPECT_EQ(s.name, "unit");
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.steps, 50);
  EXPECT_DOUBLE_EQ(s.step_length_s, 0.3);
  ASSERT_EQ(s.platoons.size(), 1u);
  const auto& v = s.platoons[0].vehicles;
  ASSERT_EQ(v.size(), 3u);
  // Default spacing: each vehicle starts the desired gap behind the one ahead.
  EXPECT_DOUBLE_EQ(v[0].initial_position_m, 100.0);
  EXPECT_DOUBLE_EQ(v[1].initial_position_m, 100.0 - 5.0 - 8.0);
  EXPECT_DOUBLE_EQ(v[2].initial_position_m, 87.0 - 4.0 - 8.0);
  EXPECT_DOUBLE_EQ(v[2].initial_speed_mps, 25.0);
  // Flows default to predecessor -> follower.
  ASSERT_EQ(s.network.flows.size(), 2u);
  EXPECT_EQ(s.network.flows[1].from, "v2");
  EXPECT_EQ(s.network.flows[1].to, "v3");
  ASSERT_EQ(s.network.forced_delays.size(), 1u);
  EXPECT_EQ(s.network.forced_delays[0].delay_steps, 4);
  EXPECT_EQ(s.control.horizon_steps, 5);
}

TEST_F(ScenarioFile, RejectsAnUnknownKeyWithItsLine) {
  const std::string message = ErrorFor(Replace(ValidText(), "  desired_gap_m: 8\n", "  desired_gap: 8\n"));
  EXPECT_NE(message.find(path_.string() + ":20:"), std::string::npos) << message;
  EXPECT_NE(message.find("'control.desired_gap'"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key"), std::string::npos) << message;
  EXPECT_NE(message.find("desired_gap_m"), std::string::npos) << message;
}

TEST_F(ScenarioFile, RejectsANegativeStepLength) {
  const std::string message = ErrorFor(Replace(ValidText(), "step_length_s: 0.3", "step_length_s: -0.3"));
  EXPECT_NE(
      message.find(":4: field 'step_length_s' has value '-0.3'; expected a whole number of milliseconds from 0.001 s"),
      std::string::npos)
      << message;
}

TEST_F(ScenarioFile, RejectsANonNumericWeight) {
  const std::string message = ErrorFor(Replace(ValidText(), "input: 0.1", "input: abc"));
  EXPECT_NE(message.find(":21: field 'control.weights.input' has value 'abc'; expected a number"), std::string::npos)
      << message;
}

TEST_F(ScenarioFile, RejectsAnUnknownReadingBeyondTheHorizon) {
  const std::string message = ErrorFor(Replace(ValidText(), "control:\n", "control:\n  beyond_horizon: extrapolate\n"));
  EXPECT_NE(message.find("field 'control.beyond_horizon' has value 'extrapolate'"), std::string::npos) << message;
  EXPECT_NE(message.find("zero"), std::string::npos) << "names what it expected: " << message;
}

TEST_F(ScenarioFile, RejectsAnUnknownSafetyBrake) {
  const std::string message = ErrorFor(Replace(ValidText(), "control:\n", "control:\n  safety_brake: always\n"));
  EXPECT_NE(message.find("field 'control.safety_brake' has value 'always'"), std::string::npos) << message;
  EXPECT_NE(message.find("emergency"), std::string::npos) << "names what it expected: " << message;
  const std::string codesign =
      ErrorFor(Replace(ValidText(), "control:\n", "control:\n  codesign: {safety_brake: true}\n"));
  EXPECT_NE(codesign.find("field 'control.codesign.safety_brake' has value 'true'"), std::string::npos) << codesign;
}

TEST_F(ScenarioFile, RejectsAReferenceOnAVehicleThatDoesNotExist) {
  const std::string message = ErrorFor(Replace(ValidText(), "  - vehicle: v1\n", "  - vehicle: v9\n"));
  EXPECT_NE(message.find(":16: field 'references[0].vehicle' has value 'v9'; expected the id of a vehicle"),
            std::string::npos)
      << message;
}

TEST_F(ScenarioFile, RejectsAMissingSumoNetworkFile) {
  const std::string message = ErrorFor(Replace(ValidText(), kNetwork, "/nonexistent/road.net.xml"));
  EXPECT_NE(message.find(":6: field 'sumo.network' has value '/nonexistent/road.net.xml'; expected an existing "
                         "SUMO network file"),
            std::string::npos)
      << message;
}

TEST_F(ScenarioFile, RejectsAReferenceOnAFollower) {
  const std::string message = ErrorFor(Replace(ValidText(), "  - vehicle: v1\n", "  - vehicle: v2\n"));
  EXPECT_NE(message.find("expected a platoon leader"), std::string::npos) << message;
}

TEST_F(ScenarioFile, RejectsAForcedDelayOnAFlowThatDoesNotExist) {
  const std::string message =
      ErrorFor(Replace(ValidText(), "{from: v1, to: v2, sent_step", "{from: v1, to: v3, sent_step"));
  EXPECT_NE(message.find("field 'network.forced_delays[0].to' has value 'v3'"), std::string::npos) << message;
}

TEST_F(ScenarioFile, RejectsAnIntegerFieldGivenAFraction) {
  const std::string message = ErrorFor(Replace(ValidText(), "steps: 50", "steps: 50.5"));
  EXPECT_NE(message.find(":3: field 'steps' has value '50.5'; expected a whole number"), std::string::npos) << message;
}

TEST_F(ScenarioFile, AListWhereANumberBelongsIsCalledAList) {
  const std::string message = ErrorFor(Replace(ValidText(), "steps: 50", "steps: [50]"));
  EXPECT_NE(message.find(":3: field 'steps' is a list; expected"), std::string::npos) << message;
}

TEST_F(ScenarioFile, RejectsAMissingRequiredField) {
  const std::string message = ErrorFor(Replace(ValidText(), "seed: 3\n", ""));
  EXPECT_NE(message.find("field 'seed' has value (missing)"), std::string::npos) << message;
}

TEST_F(ScenarioFile, RejectsOverlappingVehicles) {
  const std::string message = ErrorFor(Replace(ValidText(), "        length_m: 4\n", "        position_m: 97\n"));
  EXPECT_NE(message.find("field 'platoons[0].vehicles[1].position_m' has value '97'"), std::string::npos) << message;
}

TEST_F(ScenarioFile, ReportsYamlSyntaxErrorsWithTheLine) {
  const std::string message = ErrorFor(Replace(ValidText(), "  route: [hw]\n", "  route: [hw\n"));
  EXPECT_NE(message.find("YAML syntax error"), std::string::npos) << message;
  EXPECT_TRUE(std::regex_search(message, std::regex(":[0-9]+: "))) << message;
}

TEST(ShippedScenarios, EveryFileInScenariosLoads) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TANDEM_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadScenario(entry.path())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 1);
}

}  // namespace
}  // namespace tandem
