// The scenario against its SUMO network and the strict reading of its file
// (docs/reliability.md, findings 4, 5, 8 and 9): each bad input is an
// InputError naming the file, the line, the field and what was expected,
// before anything runs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <string>

#include "core/errors.h"
#include "scenario/scenario_loader.h"
#include "scenario/sumo_net.h"

namespace tandem {
namespace {

const std::string kSource = TANDEM_SOURCE_DIR;
const std::string kHighway = kSource + "/sumo_networks/highway/highway.net.xml";
const std::string kRing = kSource + "/sumo_networks/ring/ring.net.xml";

std::string Valid(const std::string& network = kHighway, const std::string& route = "[hw]") {
  return "name: check\n"         // 1
         "seed: 3\n"             // 2
         "steps: 50\n"           // 3
         "step_length_s: 0.3\n"  // 4
         "sumo:\n"               // 5
         "  network: " +
         network +
         "\n"  // 6
         "  route: " +
         route +
         "\n"                                                  // 7
         "platoons:\n"                                         // 8
         "  - id: p1\n"                                        // 9
         "    lane: 0\n"                                       // 10
         "    leader_position_m: 100\n"                        // 11
         "    cruise_speed_mps: 25\n"                          // 12
         "    vehicles:\n"                                     // 13
         "      - id: v1\n"                                    // 14
         "      - id: v2\n"                                    // 15
         "control:\n"                                          // 16
         "  desired_gap_m: 8\n"                                // 17
         "network:\n"                                          // 18
         "  base_stations: [{id: bs1, x_m: 500, y_m: 30}]\n";  // 19
}

class NetworkCheck : public ::testing::Test {
 protected:
  std::string ErrorFor(const std::string& text) {
    path_ = std::filesystem::temp_directory_path() /
            ("tandem_check_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()) + ".yaml");
    std::ofstream(path_) << text;
    try {
      LoadScenario(path_);
    } catch (const InputError& error) {
      return error.what();
    }
    ADD_FAILURE() << "expected an InputError for:\n" << text;
    return "";
  }
  void TearDown() override { std::filesystem::remove(path_); }
  static std::string Replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  }
  void ExpectError(const std::string& text, const std::string& located, const std::string& expected) {
    const std::string message = ErrorFor(text);
    EXPECT_NE(message.find(path_.string() + located), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
  std::filesystem::path path_;
};

TEST_F(NetworkCheck, TheValidTextLoads) {
  EXPECT_NO_THROW(LoadScenario([&] {
    path_ = std::filesystem::temp_directory_path() / "tandem_check_valid.yaml";
    std::ofstream(path_) << Valid();
    return path_;
  }()));
}

TEST_F(NetworkCheck, ARouteEdgeThatDoesNotExist) {
  ExpectError(Valid(kHighway, "[hw, nowhere]"), ":7: field 'sumo.route'",
              "'nowhere' is not an edge of highway.net.xml");
}

TEST_F(NetworkCheck, ARouteWhoseEdgesDoNotConnect) {
  const std::string text =
      Replace(Replace(Valid(kRing, "[ring_0, ring_2]"), "cruise_speed_mps: 25", "cruise_speed_mps: 10"),
              "leader_position_m: 100", "leader_position_m: 60");
  ExpectError(text, ":7: field 'sumo.route'", "'ring_0' has no connection to 'ring_2'");
}

TEST_F(NetworkCheck, ALaneThatDoesNotExist) {
  ExpectError(Replace(Valid(), "lane: 0", "lane: 99"), ":10: field 'platoons[0].lane'", "from 0 to 2");
}

TEST_F(NetworkCheck, ALeaderBeyondTheNetwork) {
  ExpectError(Replace(Valid(), "leader_position_m: 100", "leader_position_m: 30000"),
              ":14: field 'platoons[0].vehicles[0].position_m'", "the length of the route's first edge 'hw'");
}

TEST_F(NetworkCheck, ALoopRouteOnAnOpenRoad) {
  ExpectError(Replace(Valid(), "  route: [hw]\n", "  route: [hw]\n  loop: true\n"), ":8: field 'sumo.loop'",
              "leads back to its first");
}

TEST_F(NetworkCheck, AFollowerWithoutAFlowFromItsPredecessor) {
  const std::string reversed = Valid() + "  flows: [{from: v2, to: v1}]\n";
  ExpectError(reversed, ":20: field 'network.flows'", "'v2' has none from 'v1' (a flow runs the other way");
}

TEST_F(NetworkCheck, AGapOfZero) {
  ExpectError(Replace(Valid(), "desired_gap_m: 8", "desired_gap_m: 0"),
              ":15: field 'platoons[0].vehicles[1].position_m'", "with a gap of at least 0.5 m");
}

TEST_F(NetworkCheck, NoBaseStationForScheduledFlows) {
  ExpectError(Replace(Valid(), "  base_stations: [{id: bs1, x_m: 500, y_m: 30}]\n", "  phi: 0.99\n"),
              ":19: field 'network.base_stations' has value (nothing)", "a base station");
}

TEST_F(NetworkCheck, AStepLengthBelowSumosResolution) {
  ExpectError(Replace(Valid(), "step_length_s: 0.3", "step_length_s: 0.0004"), ":4: field 'step_length_s'",
              "from 0.001 s");
}

TEST_F(NetworkCheck, ACruiseSpeedAboveTheLaneLimit) {
  ExpectError(Replace(Valid(), "cruise_speed_mps: 25", "cruise_speed_mps: 45"),
              ":14: field 'platoons[0].vehicles[0].speed_mps'", "the speed limit of lane 0 of 'hw' (40 m/s");
}

TEST_F(NetworkCheck, AnEdgeFileGivenAsTheNetwork) {
  const std::string message = ErrorFor(Valid(kSource + "/sumo_networks/highway/highway.edg.xml"));
  EXPECT_NE(message.find("highway.edg.xml:"), std::string::npos) << message;
  EXPECT_NE(message.find("the root element is <edges>; expected <net>"), std::string::npos) << message;
}

TEST_F(NetworkCheck, ANetworkWithANegativeLaneLength) {
  const auto net = std::filesystem::temp_directory_path() / "tandem_check_negative.net.xml";
  std::ifstream in(kHighway);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = Replace(text, "length=\"20000.00\"", "length=\"-5.00\"");
  std::ofstream(net) << text;
  const std::string message = ErrorFor(Valid(net.string()));
  EXPECT_NE(message.find(net.string() + ":"), std::string::npos) << message;
  EXPECT_NE(message.find("lane 'hw_0' has length '-5.00'; expected a number > 0"), std::string::npos) << message;
  std::filesystem::remove(net);
}

TEST_F(NetworkCheck, DuplicateKeysAreErrorsAtAnyDepth) {
  ExpectError(Replace(Valid(), "seed: 3\n", "seed: 1\nseed: 2\n"), ":3: field 'seed' is given again",
              "first given on line 2");
  ExpectError(Replace(Valid(), "  desired_gap_m: 8\n", "  desired_gap_m: 8\n  desired_gap_m: 9\n"),
              ":18: field 'control.desired_gap_m' is given again", "each key once");
}

TEST_F(NetworkCheck, ASecondYamlDocumentIsAnError) {
  ExpectError(Valid() + "---\nname: other\n", ":21: a second YAML document", "one scenario per file");
}

TEST_F(NetworkCheck, NamesAreSafeForFilesAndCsv) {
  ExpectError(Replace(Valid(), "name: check", "name: ../../escape"), ":1: field 'name'", "letters, digits");
  ExpectError(Replace(Valid(), "name: check", "name: /tmp/absolute"), ":1: field 'name'", "letters, digits");
  ExpectError(Replace(Valid(), "      - id: v2\n", "      - id: \"v\\nx\"\n"),
              ":15: field 'platoons[0].vehicles[1].id'", "letters, digits");
}

TEST_F(NetworkCheck, AFolderGivenAsTheScenario) {
  try {
    LoadScenario(std::filesystem::temp_directory_path());
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("is not a regular file"), std::string::npos) << error.what();
  }
}

TEST_F(NetworkCheck, AnOverLongNetworkPath) {
  const std::string message = ErrorFor(Valid(std::string(300, 'a') + "/x.net.xml"));
  EXPECT_NE(message.find(":6: field 'sumo.network'"), std::string::npos) << message;
}

TEST(SumoNet, ReadsTheShippedNetworks) {
  const SumoNet ring = ReadSumoNet(kRing);
  EXPECT_EQ(ring.edges.size(), 4u);
  EXPECT_TRUE(ring.Connects("ring_3", "ring_0"));
  EXPECT_FALSE(ring.Connects("ring_0", "ring_2"));
  const SumoNet highway = ReadSumoNet(kHighway);
  ASSERT_EQ(highway.edges.count("hw"), 1u);
  EXPECT_EQ(highway.edges.at("hw").lanes.size(), 3u);
  EXPECT_DOUBLE_EQ(highway.edges.at("hw").length_m(), 20000.0);
  EXPECT_DOUBLE_EQ(highway.edges.at("hw").speed_limit_mps(), 40.0);
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST_F(NetworkCheck, ThePloegAndVehicleSectionsAreRead) {
  const std::string text =
      Valid() + "ploeg: {headway_s: 0.8, kp: 0.3, kd: 0.6, standstill_m: 3}\nvehicle: {actuator_lag_s: 0.4}\n";
  path_ = std::filesystem::temp_directory_path() / "tandem_check_ploeg.yaml";
  std::ofstream(path_) << text;
  const Scenario scenario = LoadScenario(path_);
  EXPECT_EQ(scenario.ploeg.headway_s, 0.8);
  EXPECT_EQ(scenario.ploeg.standstill_m, 3.0);
  EXPECT_EQ(scenario.vehicle.actuator_lag_s, 0.4);
  ExpectError(Valid() + "vehicle: {actuator_lag_s: -1}\n", ":20: field 'vehicle.actuator_lag_s'", "from 0 to 10 s");
  ExpectError(Valid() + "ploeg: {headway_s: 0}\n", ":20: field 'ploeg.headway_s'", "a time headway > 0 s");
}

}  // namespace
}  // namespace tandem
