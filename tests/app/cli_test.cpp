// The tandem executable: exit codes and messages.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace tandem {
namespace {

const std::string kTandem = TANDEM_EXECUTABLE;

std::string Scenario(const std::string& name) { return (testing::SourceDir() / "scenarios" / name).string(); }

TEST(Cli, HelpExitsZeroForEveryCommand) {
  for (const std::string command : {"", " run", " validate", " sumo-args"}) {
    const auto result = testing::RunCommand(kTandem + command + " --help");
    EXPECT_EQ(result.exit_code, 0) << command << "\n" << result.output;
    EXPECT_NE(result.output.find("Usage"), std::string::npos) << result.output;
  }
}

TEST(Cli, ValidateAcceptsAShippedScenario) {
  const auto result = testing::RunCommand(kTandem + " validate " + Scenario("quickstart.yaml"));
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find(": ok"), std::string::npos) << result.output;
}

TEST(Cli, ValidateRejectsABadFileWithExitTwoAndThePlace) {
  const auto dir = testing::FreshDir("cli_validate");
  std::string text = testing::ReadFile(Scenario("quickstart.yaml"));
  text.replace(text.find("step_length_s: 0.3"), 18, "step_length_s: -1");
  // Keep the network path valid from the new folder.
  text.replace(text.find("../sumo_networks"), 16, (testing::SourceDir() / "sumo_networks").string());
  const auto file = dir / "bad.yaml";
  std::ofstream(file) << text;
  const auto result = testing::RunCommand(kTandem + " validate " + file.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find(file.string() + ":7: field 'step_length_s' has value '-1'"), std::string::npos)
      << result.output;
}

TEST(Cli, MissingFileAndUnknownMethodAreUsageErrors) {
  EXPECT_EQ(testing::RunCommand(kTandem + " validate /nonexistent.yaml").exit_code, 2);
  EXPECT_EQ(testing::RunCommand(kTandem + " run " + Scenario("quickstart.yaml") + " --method magic").exit_code, 2);
  EXPECT_EQ(testing::RunCommand(kTandem + " frobnicate").exit_code, 2);
}

TEST(Cli, RunWritesEveryOutput) {
  const auto out = testing::FreshDir("cli_run");
  const auto result = testing::RunCommand(kTandem + " run " + Scenario("quickstart.yaml") +
                                          " --method cacc --seed 9 --quiet --no-render --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_TRUE(result.output.empty()) << "--quiet prints nothing: " << result.output;
  for (const char* file : {"steps.csv", "summary.json", "fcd.xml", "sumo.log"}) {
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  }
  const auto summary = nlohmann::json::parse(testing::ReadFile(out / "summary.json"));
  EXPECT_EQ(summary.at("seed"), 9) << "--seed overrides the scenario's";
  const auto rows = testing::ReadCsv(out / "steps.csv");
  ASSERT_FALSE(rows.empty());
  for (const char* column : {"k", "time_s", "vehicle", "method", "position_m", "speed_mps", "accel_mps2", "gap_m",
                             "length_m", "gap_error_m", "reference_error_m", "info_age_used_steps"}) {
    EXPECT_EQ(rows.front().count(column), 1u) << column;
  }
}

TEST(Cli, RenderOfAFolderWithoutARunIsAnInputError) {
  const auto dir = testing::FreshDir("cli_render_empty");
  const auto result = testing::RunCommand(kTandem + " render " + dir.string());
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("summary.json"), std::string::npos) << result.output;
}

TEST(Cli, SumoArgsPrintsACommandForATraciServer) {
  const auto result = testing::RunCommand(kTandem + " sumo-args " + Scenario("quickstart.yaml") + " --port 9999");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("--step-method.ballistic true"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("--remote-port 9999"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(Cli, NetworkAloneWritesItsFilesAndIsReproducible) {
  const auto a = testing::FreshDir("cli_network_a");
  const auto b = testing::FreshDir("cli_network_b");
  const std::string command = kTandem + " network " + Scenario("paper.yaml") + " --quiet --out ";
  ASSERT_EQ(testing::RunCommand(command + a.string()).exit_code, 0);
  ASSERT_EQ(testing::RunCommand(command + b.string()).exit_code, 0);
  EXPECT_EQ(testing::ReadFile(a / "packets.csv"), testing::ReadFile(b / "packets.csv"));
  EXPECT_EQ(testing::ReadFile(a / "hops.csv"), testing::ReadFile(b / "hops.csv"));

  const auto packets = testing::ReadCsv(a / "packets.csv");
  ASSERT_FALSE(packets.empty());
  for (const char* column : {"packet_id", "flow", "origin", "destination", "sent_step", "predicted_arrival_step",
                             "arrival_step", "on_time"}) {
    EXPECT_EQ(packets.front().count(column), 1u) << column;
  }
  const auto hops = testing::ReadCsv(a / "hops.csv");
  ASSERT_FALSE(hops.empty());
  for (const char* column :
       {"packet_id", "link", "groups", "start_step", "reserved_steps", "attempts", "success_step"}) {
    EXPECT_EQ(hops.front().count(column), 1u) << column;
  }
  // The paper's forced delays: the packets cps1 sends at 10..12 arrive 4 steps later.
  for (const auto& p : packets) {
    const int sent = std::stoi(p.at("sent_step"));
    if (p.at("flow") == "cps1->cps2" && sent >= 10 && sent <= 12) {
      EXPECT_EQ(p.at("arrival_step"), std::to_string(sent + 4));
    }
    if (p.at("flow") == "cps2->cps3" && !p.at("arrival_step").empty()) {
      EXPECT_EQ(std::stoi(p.at("arrival_step")) - sent, 1) << "pinned to one step";
    }
  }
  const auto topology = nlohmann::json::parse(testing::ReadFile(a / "topology.json"));
  EXPECT_EQ(topology.at("links").size(), 6u);
  EXPECT_EQ(topology.at("groups").size(), 8u);  // each vehicle's tx and rx, the base station's rx and tx
  const auto summary = nlohmann::json::parse(testing::ReadFile(a / "summary.json"));
  EXPECT_EQ(summary.at("network_packets").at("phi"), 0.99);
  EXPECT_EQ(summary.at("network_schedule").at("capacity_violations"), 0);
  EXPECT_GE(summary.at("network_solve_ms").at("p95").get<double>(),
            summary.at("network_solve_ms").at("median").get<double>());
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

// The README's TraCI recipe from a fresh folder: sumo-args creates the
// output folder, passes the seed, and a sumo started with its words serves
// a tandem run to completion.
TEST(Cli, TheReadmesTraciRecipeWorksFromAFreshFolder) {
  const auto out = testing::FreshDir("cli_traci_recipe") / "run";  // does not exist yet
  const int port = testing::FreeLoopbackPort();
  const auto args = testing::RunCommand(kTandem + " sumo-args " + Scenario("quickstart.yaml") + " --port " +
                                        std::to_string(port) + " --seed 7 --out " + out.string());
  ASSERT_EQ(args.exit_code, 0) << args.output;
  EXPECT_TRUE(std::filesystem::is_directory(out)) << "sumo-args creates the folder the server writes into";
  EXPECT_NE(args.output.find("--seed 7 "), std::string::npos) << args.output;
  const std::string words =
      args.output.substr(args.output.find(' ') + 1, args.output.find('\n') - args.output.find(' ') - 1);
  const std::string server = std::string(SUMO_BINARY) + " " + words + " > /dev/null 2>&1 &";
  ASSERT_EQ(std::system(server.c_str()), 0);
  const auto run =
      testing::RunCommand(kTandem + " run " + Scenario("quickstart.yaml") + " --traci " + std::to_string(port) +
                          " --method cacc-oracle --quiet --no-render --out " + out.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const auto summary = nlohmann::json::parse(testing::ReadFile(out / "summary.json"));
  EXPECT_EQ(summary.at("sumo").at("backend"), "traci");
  EXPECT_TRUE(summary.at("completed").get<bool>());
  EXPECT_NE(testing::ReadFile(out / "fcd.xml").find("</fcd-export>"), std::string::npos);
}

}  // namespace
}  // namespace tandem
