// A user's own SUMO world (docs/tutorial.md): run folders that say where
// they came from and reopen in SUMO, tandem init on a netgenerate network,
// platoons on their own routes among background traffic, sumo-gui, and a
// video that browsers play.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>

#include "test_support.h"

namespace tandem {
namespace {

const std::string kTandem = TANDEM_EXECUTABLE;

std::string Shipped(const std::string& name) { return (testing::SourceDir() / "scenarios" / name).string(); }

// A SUMO tool next to the sumo binary the build found.
std::string SumoTool(const std::string& name) {
  return (std::filesystem::path(SUMO_BINARY).parent_path() / name).string();
}

bool OnPath(const std::string& program) {
  return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0;
}

// A 3 x 3 grid of 200 m blocks, as a user would make one.
std::filesystem::path Grid(const std::filesystem::path& dir) {
  const auto net = dir / "grid.net.xml";
  const auto made =
      testing::RunCommand(SumoTool("netgenerate") + " --grid --grid.number 3 --grid.length 200 -o " + net.string());
  EXPECT_EQ(made.exit_code, 0) << made.output;
  return net;
}

TEST(UserWorld, ARunFolderSaysWhereItCameFromAndReopensInSumo) {
  const auto dir = testing::FreshDir("world_provenance");
  const auto out = dir / "run";
  const auto run = testing::RunCommand(kTandem + " run " + Shipped("quickstart.yaml") +
                                       " --method cacc-oracle --quiet --no-render --seed 5 --set "
                                       "control.weights.input=0.25 --out " +
                                       out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto provenance = nlohmann::json::parse(testing::ReadFile(out / "provenance.json"));
  EXPECT_EQ(provenance.at("tandem_version").get<std::string>().rfind("0.1.0", 0), 0u) << provenance.dump();
  EXPECT_NE(provenance.at("sumo").at("version").get<std::string>().find("1."), std::string::npos);
  EXPECT_EQ(provenance.at("seed"), 5);
  EXPECT_NE(provenance.at("command_line").dump().find("control.weights.input=0.25"), std::string::npos);
  EXPECT_FALSE(provenance.at("started_at_utc").get<std::string>().empty());
  const std::string resolved = testing::ReadFile(out / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("input: 0.25"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("seed: 5"), std::string::npos) << resolved;

  // The .sumocfg loads in SUMO, from any folder.
  const auto sumo = testing::RunCommand(std::string(SUMO_BINARY) + " -c " + (out / "run.sumocfg").string());
  EXPECT_EQ(sumo.exit_code, 0) << sumo.output;
  // The resolved scenario alone reruns the run.
  const auto again = testing::RunCommand(kTandem + " run " + (out / "scenario.resolved.yaml").string() +
                                         " --method cacc-oracle --quiet --no-render --out " + (dir / "again").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(testing::ReadFile(out / "steps.csv"), testing::ReadFile(dir / "again" / "steps.csv"));
}

TEST(UserWorld, InitOnANetgenerateGridGivesAScenarioThatRuns) {
  const auto dir = testing::FreshDir("world_init");
  const auto net = Grid(dir);
  const auto scenario = dir / "mine.yaml";
  const auto init =
      testing::RunCommand(kTandem + " init --net " + net.string() + " --vehicles 4 --out " + scenario.string());
  ASSERT_EQ(init.exit_code, 0) << init.output;
  EXPECT_EQ(testing::RunCommand(kTandem + " validate " + scenario.string()).exit_code, 0);
  const auto again = testing::RunCommand(kTandem + " init --net " + net.string() + " --out " + scenario.string());
  EXPECT_EQ(again.exit_code, 2) << "an existing file is kept without --force: " << again.output;
  const auto run = testing::RunCommand(kTandem + " run " + scenario.string() + " --quiet --no-render --out " +
                                       (dir / "out").string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto summary = nlohmann::json::parse(testing::ReadFile(dir / "out" / "summary.json"));
  EXPECT_TRUE(summary.at("completed").get<bool>());
  EXPECT_EQ(summary.at("vehicles").size(), 4u);
  EXPECT_EQ(summary.at("collisions"), 0);
}

// Each way init can fail names what is wrong, exits with 2 and writes no
// scenario.
TEST(UserWorld, InitSaysWhatIsWrongAndWritesNothing) {
  const auto dir = testing::FreshDir("world_init_errors");
  const auto net = Grid(dir);
  std::ofstream(dir / "bad.net.xml") << "hello\n";
  const auto out = dir / "a.yaml";
  const struct {
    std::string args;
    std::string said;
  } cases[] = {
      {"--net " + (dir / "none.net.xml").string(), "none.net.xml: cannot read the SUMO network"},
      {"--net " + (dir / "bad.net.xml").string(), "expected <net>, a SUMO network"},
      {"--net " + net.string() + " --vehicles 200", "no passenger edge is long enough"},
      {"--net " + net.string() + " --vehicles 1", "--vehicles: Value 1 not in range 2 to 200"},
  };
  for (const auto& c : cases) {
    const auto init = testing::RunCommand(kTandem + " init " + c.args + " --out " + out.string());
    EXPECT_EQ(init.exit_code, 2) << c.args << ": " << init.output;
    EXPECT_NE(init.output.find(c.said), std::string::npos) << c.args << ": " << init.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
  }
  const auto unwritable =
      testing::RunCommand(kTandem + " init --net " + net.string() + " --out " + (dir / "missing" / "a.yaml").string());
  EXPECT_EQ(unwritable.exit_code, 2) << unwritable.output;
  EXPECT_NE(unwritable.output.find("a.yaml: cannot write the scenario"), std::string::npos) << unwritable.output;
}

TEST(UserWorld, PlatoonsOnTheirOwnRoutesAmongBackgroundTraffic) {
  const auto dir = testing::FreshDir("world_own");
  const auto net = Grid(dir);
  std::ofstream(dir / "types.add.xml") << "<additional>\n  <vType id=\"truck\" vClass=\"truck\" length=\"12\"/>\n"
                                          "</additional>\n";
  std::ofstream(dir / "background.rou.xml")
      << "<routes>\n  <flow id=\"bg\" begin=\"0\" end=\"15\" number=\"4\" from=\"C0C1\" to=\"C1C2\"/>\n</routes>\n";
  std::ofstream(dir / "own.yaml")
      << "name: own\nseed: 2\nsteps: 60\nstep_length_s: 0.3\n"
         "sumo:\n  network: grid.net.xml\n  route: [A0A1, A1A2]\n"
         "  additional_files: [types.add.xml]\n  route_files: [background.rou.xml]\n"
         "  extra_args: [\"--lateral-resolution\", \"0.8\"]\n  outputs: {tripinfo: true, emission: true}\n"
         "platoons:\n"
         "  - id: west\n    leader_position_m: 60\n    cruise_speed_mps: 10\n"
         "    vehicles: [{id: w1}, {id: w2, length_m: 12, vtype: truck}]\n"
         "  - id: middle\n    route: [B0B1, B1B2]\n    leader_position_m: 60\n    cruise_speed_mps: 10\n"
         "    vehicles: [{id: m1}, {id: m2}]\n"
         "network:\n  base_stations: [{id: bs, x_m: 200, y_m: 200, receiver_capacity: 2, transmitter_capacity: 2}]\n";
  const auto out = dir / "out";
  const auto run = testing::RunCommand(kTandem + " run " + (dir / "own.yaml").string() + " --quiet --no-render --out " +
                                       out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(nlohmann::json::parse(testing::ReadFile(out / "summary.json")).at("completed").get<bool>());
  const std::string vehicles = testing::ReadFile(out / "vehicles.rou.xml");
  EXPECT_NE(vehicles.find("edges=\"A0A1 A1A2\""), std::string::npos) << vehicles;
  EXPECT_NE(vehicles.find("edges=\"B0B1 B1B2\""), std::string::npos) << vehicles;
  EXPECT_NE(vehicles.find("type=\"truck\""), std::string::npos) << vehicles;
  EXPECT_NE(testing::ReadFile(out / "run.sumocfg").find("<lateral-resolution value=\"0.8\"/>"), std::string::npos);
  // SUMO drove the background flow and wrote the outputs the scenario asked for.
  EXPECT_NE(testing::ReadFile(out / "fcd.xml").find("id=\"bg.0\""), std::string::npos);
  EXPECT_NE(testing::ReadFile(out / "tripinfo.xml").find("id=\"w1\""), std::string::npos) << "unfinished trips too";
  EXPECT_NE(testing::ReadFile(out / "emission.xml").find("id=\"w1\""), std::string::npos);
  EXPECT_NE(testing::ReadFile(out / "fcd.xml").find("id=\"m2\""), std::string::npos);
  int truck_rows = 0;
  for (const auto& row : testing::ReadCsv(out / "steps.csv")) {
    if (row.at("vehicle") == "w2") truck_rows += row.at("length_m") == "12";
  }
  EXPECT_EQ(truck_rows, 60);
  EXPECT_EQ(testing::RunCommand(std::string(SUMO_BINARY) + " -c " + (out / "run.sumocfg").string()).exit_code, 0);
}

// SUMO's load errors do not name their file: Tandem's message names the
// route file beside the network, on one line.
TEST(UserWorld, AnErrorInAUsersRouteFileNamesTheRouteFile) {
  const auto dir = testing::FreshDir("world_bad_route");
  const auto routes = dir / "mine.rou.xml";
  std::ofstream(routes) << "<routes>\n  <vehicle id=\"x\" depart=\"0\"><route edges=\"NOPE\"/></vehicle>\n</routes>\n";
  const auto run = testing::RunCommand(kTandem + " run " + Shipped("quickstart.yaml") + " --set 'sumo.route_files=[" +
                                       routes.string() + "]' --quiet --no-render --out " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("with the route file " + routes.string() + ": The edge 'NOPE'"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("known.\n"), std::string::npos) << "SUMO's two lines are one: " << run.output;
}

// A SUMO user's own configuration, as sumo --save-configuration writes it:
// tandem init --sumocfg takes it, and the run has its network, its
// background traffic, its begin time and its step length.
TEST(UserWorld, ASumocfgFromSaveConfigurationRunsThroughSumoConfig) {
  const auto dir = testing::FreshDir("world_sumocfg");
  const auto net = Grid(dir);
  std::ofstream(dir / "flow.rou.xml")
      << "<routes>\n  <flow id=\"bg\" begin=\"0\" end=\"60\" period=\"4\" from=\"B0B1\" to=\"B1B2\"/>\n</routes>\n";
  const auto config = dir / "my.sumocfg";
  ASSERT_EQ(testing::RunCommand("cd " + dir.string() + " && " + std::string(SUMO_BINARY) +
                                " -n grid.net.xml -r flow.rou.xml --step-length 0.3 --begin 3 --save-configuration " +
                                config.string())
                .exit_code,
            0);
  const auto scenario = dir / "mine.yaml";
  const auto init =
      testing::RunCommand(kTandem + " init --sumocfg " + config.string() + " --vehicles 3 --out " + scenario.string());
  ASSERT_EQ(init.exit_code, 0) << init.output;
  EXPECT_NE(testing::ReadFile(scenario).find("config: my.sumocfg"), std::string::npos);
  const auto out = dir / "out";
  const auto run = testing::RunCommand(kTandem + " run " + scenario.string() +
                                       " --max-steps 60 --quiet --no-render --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string fcd = testing::ReadFile(out / "fcd.xml");
  EXPECT_NE(fcd.find("<timestep time=\"3.00"), std::string::npos) << "the configuration's begin";
  EXPECT_NE(fcd.find("<timestep time=\"3.30"), std::string::npos) << "and its step length";
  EXPECT_NE(fcd.find("id=\"bg.0\""), std::string::npos) << "and its route file's traffic";
  const std::string resolved = testing::ReadFile(out / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("begin_s: 3"), std::string::npos) << resolved;
  EXPECT_NE(resolved.find("flow.rou.xml"), std::string::npos) << resolved;

  const auto mismatch = testing::RunCommand(kTandem + " validate " + scenario.string() + " --set step_length_s=0.5");
  EXPECT_EQ(mismatch.exit_code, 2) << mismatch.output;
  EXPECT_NE(mismatch.output.find("the step-length of my.sumocfg (0.3 s)"), std::string::npos) << mismatch.output;
  const auto as_scenario = testing::RunCommand(kTandem + " run " + config.string());
  EXPECT_EQ(as_scenario.exit_code, 2) << as_scenario.output;
  EXPECT_NE(as_scenario.output.find("a SUMO configuration, not a Tandem scenario"), std::string::npos)
      << as_scenario.output;
}

TEST(UserWorld, TheGuiRunsUnderXvfbAndTheSumocfgOpensInSumoGui) {
  if (!OnPath("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb): the --gui test needs it";
  const auto dir = testing::FreshDir("world_gui");
  const auto out = dir / "run";
  const auto shot = dir / "sumo_gui.png";
  const auto run =
      testing::RunCommand("xvfb-run -a -s '-screen 0 1600x900x24' " + kTandem + " run " + Shipped("paper.yaml") +
                          " --gui --screenshot " + shot.string() + " --quiet --no-render --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto summary = nlohmann::json::parse(testing::ReadFile(out / "summary.json"));
  EXPECT_EQ(summary.at("sumo").at("backend"), "traci");
  EXPECT_TRUE(summary.at("completed").get<bool>());
  ASSERT_TRUE(std::filesystem::exists(shot));
  EXPECT_GT(std::filesystem::file_size(shot), 1000u);
  const auto gui = testing::RunCommand("xvfb-run -a " + SumoTool("sumo-gui") + " -c " + (out / "run.sumocfg").string() +
                                       " --start --quit-on-end");
  EXPECT_EQ(gui.exit_code, 0) << gui.output;
}

TEST(UserWorld, WithoutADisplayTheGuiSaysHowToGetOne) {
  const auto run =
      testing::RunCommand("env -u DISPLAY -u WAYLAND_DISPLAY " + kTandem + " run " + Shipped("quickstart.yaml") +
                          " --gui --quiet --no-render --out " + testing::FreshDir("world_nodisplay").string());
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("xvfb-run"), std::string::npos) << run.output;
}

TEST(UserWorld, TheVideoIsH264) {
  if (!OnPath("ffprobe")) GTEST_SKIP() << "ffprobe is not installed (Debian package ffmpeg)";
  const auto out = testing::FreshDir("world_video") / "run";
  const auto run = testing::RunCommand(kTandem + " run " + Shipped("quickstart.yaml") +
                                       " --method cacc-oracle --max-steps 30 --quiet --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto probe = testing::RunCommand(
      "ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of "
      "csv=p=0 " +
      (out / "video" / "quickstart_cacc-oracle.mp4").string());
  EXPECT_EQ(probe.exit_code, 0) << probe.output;
  EXPECT_NE(probe.output.find("h264"), std::string::npos) << probe.output;
}

}  // namespace
}  // namespace tandem
