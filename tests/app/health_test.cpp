// Runs that say when they went wrong (docs/outputs.md "health"): the health
// block of summary.json, a warning line per kind of trouble (under --quiet
// too), --strict's exit code 3, and a platoon that takes the lanes its route
// needs and drives it to its end. The tandem executable, as a user runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.h"

namespace tandem {
namespace {

const std::string kTandem = TANDEM_EXECUTABLE;

std::string Shipped(const std::string& name) { return (testing::SourceDir() / "scenarios" / name).string(); }

// steps.csv's `column` of `vehicle`, step by step, as text (empty cells too).
std::vector<std::string> StepsColumn(const std::filesystem::path& out, const std::string& vehicle,
                                     const std::string& column) {
  std::istringstream steps(testing::ReadFile(out / "steps.csv"));
  std::string line;
  std::getline(steps, line);
  std::vector<std::string> header;
  for (std::istringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t vehicle_at = at("vehicle"), column_at = at(column);
  std::vector<std::string> values;
  while (std::getline(steps, line)) {
    std::vector<std::string> cells;
    for (std::istringstream row(line); std::getline(row, line, ',');) cells.push_back(line);
    if (cells.size() <= vehicle_at || cells[vehicle_at] != vehicle) continue;
    values.push_back(column_at < cells.size() ? cells[column_at] : std::string());  // a last cell left empty
  }
  return values;
}

std::vector<double> Speeds(const std::filesystem::path& out, const std::string& vehicle) {
  std::vector<double> speeds;
  for (const std::string& text : StepsColumn(out, vehicle, "speed_mps")) speeds.push_back(std::stod(text));
  return speeds;
}

nlohmann::json Health(const std::filesystem::path& out) {
  return nlohmann::json::parse(testing::ReadFile(out / "summary.json")).at("health");
}

// paper.yaml's leader brakes at 1.5 m/s^2 from step 10 and never stops
// braking: it stands still from about step 66 to the end (step 110).
const std::string kStallingLeader =
    " --set steps=110 --set references[0].steps[0].accel_mps2=-1.5 --set references[0].steps[1].step=105";

TEST(Health, AStalledLeaderWarnsAndStrictExitsThree) {
  const auto out = testing::FreshDir("health_stall");
  const auto strict = testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") + kStallingLeader +
                                          " --quiet --no-render --strict --out " + out.string());
  EXPECT_EQ(strict.exit_code, 3) << strict.output;
  EXPECT_NE(strict.output.find("tandem: warning: a leader stood still for longer than 10 s (1 stall"),
            std::string::npos)
      << strict.output;
  const nlohmann::json health = Health(out);
  EXPECT_FALSE(health.at("clean").get<bool>());
  EXPECT_EQ(health.at("leader_stalls").get<int>(), 1);
  EXPECT_GT(health.at("longest_stall_s").get<double>(), 10.0);
  // The DMPC plans its speed >= 0 (docs/method.md 2.9): it never asks to reverse.
  EXPECT_EQ(health.at("speed_clamps").get<int>(), 0);
  EXPECT_EQ(health.at("platoon_collisions").get<int>(), 0);

  // The PATH CACC's leader applies the reference's braking as it is, and
  // would reverse at rest: each such command is clamped and said.
  const auto lenient = testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") + kStallingLeader +
                                           " --method cacc --quiet --no-render --out " + out.string() + "_cacc");
  EXPECT_EQ(lenient.exit_code, 0) << lenient.output;
  EXPECT_NE(lenient.output.find("tandem: warning: a leader stood still"), std::string::npos) << lenient.output;
  EXPECT_NE(lenient.output.find("would have taken a speed below zero"), std::string::npos) << lenient.output;
  EXPECT_GT(Health(out.string() + "_cacc").at("speed_clamps").get<int>(), 0);
}

TEST(Health, ACleanRunSaysSoAndStrictExitsZero) {
  const auto out = testing::FreshDir("health_clean");
  const auto run = testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") +
                                       " --quiet --no-render --strict --out " + out.string());
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("warning"), std::string::npos) << run.output;
  const nlohmann::json health = Health(out);
  EXPECT_TRUE(health.at("clean").get<bool>());
  for (const char* count : {"platoon_collisions", "background_collisions", "emergency_brakes", "sumo_interventions",
                            "teleports", "speed_clamps", "leader_stalls"}) {
    EXPECT_EQ(health.at(count).get<int>(), 0) << count;
  }
  EXPECT_TRUE(health.at("route_end_step").is_null()) << "paper.yaml's road is longer than its run";
}

// The tutorial's town: two lanes, and left turns that only lane 1 leads to.
// Held on lane 0, the leader stopped at a lane end and its followers ran
// into it; now each member changes where its route needs it, leader first.
// The tutorial's town (docs/tutorial.md): netgenerate's grid of priority
// junctions, and tandem init's platoon of 4 on it.
std::filesystem::path TutorialTown(const std::filesystem::path& dir) {
  const auto net = dir / "town.net.xml";
  EXPECT_EQ(testing::RunCommand((std::filesystem::path(SUMO_BINARY).parent_path() / "netgenerate").string() +
                                " --grid --grid.number 4 --grid.length 250 --default.lanenumber 2 -o " + net.string())
                .exit_code,
            0);
  const auto scenario = dir / "town.yaml";
  EXPECT_EQ(testing::RunCommand(kTandem + " init --net " + net.string() + " --vehicles 4 --out " + scenario.string())
                .exit_code,
            0);
  return scenario;
}

// The tutorial's town under every DMPC method, and the lanes its route needs,
// taken leader first.
TEST(Health, APlatoonTakesTheLanesItsRouteNeedsInOrderAndDrivesItToTheEnd) {
  const auto dir = testing::FreshDir("health_town");
  const auto scenario = TutorialTown(dir);
  // Under every DMPC method: clean, to the end of the route.
  const auto compare =
      testing::RunCommand(kTandem + " compare " + scenario.string() +
                          " --methods predicted,worst-case,latest,zero-delay --quiet --no-render --strict --out " +
                          (dir / "compare").string());
  EXPECT_EQ(compare.exit_code, 0) << compare.output;
  for (const char* method : {"predicted", "worst-case", "latest", "zero-delay"}) {
    const nlohmann::json health = Health(dir / "compare" / method);
    EXPECT_TRUE(health.at("clean").get<bool>()) << method << ": " << health.dump();
    EXPECT_EQ(health.at("route_end_vehicle"), "v1") << method << ": the leader reached the end of its route";
  }
  const auto out = dir / "compare" / "predicted";

  // steps.csv: the step at which each vehicle first drives on lane index 1.
  std::map<std::string, int> first_on_lane_1;
  for (const char* vehicle : {"v1", "v2", "v3", "v4"}) {
    const std::vector<std::string> lanes = StepsColumn(out, vehicle, "lane");
    const auto on_1 = std::find_if(lanes.begin(), lanes.end(), [](const std::string& l) { return l.ends_with("_1"); });
    if (on_1 != lanes.end())
      first_on_lane_1.emplace(vehicle, std::stoi(StepsColumn(out, vehicle, "k")[on_1 - lanes.begin()]));
  }
  ASSERT_EQ(first_on_lane_1.size(), 4u) << "every member changed to lane 1";
  EXPECT_LT(first_on_lane_1.at("v1"), first_on_lane_1.at("v2"));
  EXPECT_LT(first_on_lane_1.at("v2"), first_on_lane_1.at("v3"));
  EXPECT_LT(first_on_lane_1.at("v3"), first_on_lane_1.at("v4"));
}

// The issue's own case: a 2 m/s truck ahead on the platoon's lane. Before,
// speed mode 0 drove all three platoon vehicles into it; now the leader's
// reference gives way to it (docs/method.md 2.8) and nothing collides.
TEST(Health, ALeaderGivesWayToASlowVehicleAhead) {
  const auto dir = testing::FreshDir("health_truck");
  const auto routes = dir / "truck.rou.xml";
  std::ofstream(routes) << "<routes>\n  <vType id=\"truck\" maxSpeed=\"2\" length=\"12\"/>\n"
                        << "  <vehicle id=\"truck\" type=\"truck\" depart=\"0\" departPos=\"330\" departLane=\"0\" "
                        << "departSpeed=\"2\"><route edges=\"hw\"/></vehicle>\n</routes>\n";
  const auto out = dir / "out";
  const auto run =
      testing::RunCommand(kTandem + " run " + Shipped("paper.yaml") + " --set 'sumo.route_files=[" + routes.string() +
                          "]' --set steps=150 --quiet --no-render --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json health = Health(out);
  EXPECT_EQ(health.at("background_collisions").get<int>(), 0) << health.dump();
  EXPECT_EQ(health.at("platoon_collisions").get<int>(), 0) << health.dump();
  EXPECT_EQ(health.at("emergency_brakes").get<int>(), 0) << health.dump();
  EXPECT_GT(health.at("traffic_capped_steps").get<int>(), 0);
  // The leader ends behind the truck near its speed, not at 25 m/s.
  const std::vector<double> speeds = Speeds(out, "cps1");
  ASSERT_EQ(speeds.size(), 150u);
  EXPECT_LT(*std::max_element(speeds.end() - 30, speeds.end()), 6.0);
}

// A vehicle of the user's traffic that appears between the leader and the
// first follower of paper.yaml (2.5 m ahead of it, 2 m/s slower) and
// leaves the road at 900 m. Without the follower's radar fallback it ran
// into it; now no collision, the cut-in is counted, and the follower
// rejoins its predecessor at the desired gap once the vehicle has gone.
TEST(Health, AFollowerStaysSafeBehindAVehicleThatCutsInAndRejoinsAfter) {
  const auto dir = testing::FreshDir("health_cut_in");
  const auto routes = dir / "cut_in.rou.xml";
  std::ofstream(routes) << "<routes>\n  <vType id=\"pushy\" length=\"3\" minGap=\"0.5\" tau=\"0.05\" decel=\"6\" "
                        << "accel=\"2\" maxSpeed=\"23\" sigma=\"0\" lcKeepRight=\"0\" lcSpeedGain=\"0\"/>\n"
                        << "  <vehicle id=\"intruder\" type=\"pushy\" "
                        << "depart=\"5\" departPos=\"318\" departLane=\"0\" departSpeed=\"23\" arrivalPos=\"900\" "
                        << "insertionChecks=\"none\"><route edges=\"hw\"/></vehicle>\n</routes>\n";
  const auto out = dir / "out";
  const auto run = testing::RunCommand(
      kTandem + " run " + Shipped("paper.yaml") + " --set 'sumo.route_files=[" + routes.string() +
      "]' --set steps=250 --set references[0].steps[0].accel_mps2=0 " + "--quiet --no-render --out " + out.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json health = Health(out);
  EXPECT_EQ(health.at("background_collisions").get<int>(), 0) << health.dump();
  EXPECT_EQ(health.at("platoon_collisions").get<int>(), 0) << health.dump();
  EXPECT_EQ(health.at("cut_ins").get<int>(), 1) << health.dump();
  EXPECT_GT(health.at("cut_in_steps").get<int>(), 50) << health.dump();
  // cps2 at the end: back behind cps1 at the desired gap of 10 m; while the
  // intruder was there, steps.csv's cut_in_gap_m held the radar's gap to it.
  const std::vector<std::string> radar = StepsColumn(out, "cps2", "cut_in_gap_m");
  EXPECT_EQ(std::count_if(radar.begin(), radar.end(), [](const std::string& cell) { return !cell.empty(); }),
            health.at("cut_in_steps").get<int>());
  const std::vector<std::string> gaps = StepsColumn(out, "cps2", "gap_m");
  ASSERT_FALSE(gaps.empty());
  EXPECT_NEAR(std::stod(gaps.back()), 10.0, 0.5) << "gap_m of cps2's last row";
}

// The shipped mixed_traffic.yaml under every DMPC method: no collision of
// any kind (compare --strict exits 0 only for clean runs), the leader held
// behind the truck, and the cut-in counted once in every run.
TEST(Health, MixedTrafficIsCleanUnderEveryDmpcMethod) {
  const auto out = testing::FreshDir("health_mixed");
  const auto compare = testing::RunCommand(
      kTandem + " compare " + Shipped("mixed_traffic.yaml") +
      " --methods predicted,worst-case,latest,zero-delay --strict --quiet --no-render --out " + out.string());
  ASSERT_EQ(compare.exit_code, 0) << compare.output;
  for (const char* method : {"predicted", "worst-case", "latest", "zero-delay"}) {
    const nlohmann::json health = Health(out / method);
    EXPECT_TRUE(health.at("clean").get<bool>()) << method << ": " << health.dump();
    EXPECT_EQ(health.at("cut_ins").get<int>(), 1) << method;
    EXPECT_GT(health.at("traffic_capped_steps").get<int>(), 100) << method << ": the truck holds the leader back";
  }
}

// The shipped town.yaml: a grid with a traffic light at every junction,
// left turns and lane changes. Under every DMPC method the leader stops at
// the red lights and drives on at green, no collision and no emergency
// brake, and the platoon drives its route to the end.
TEST(Health, TheTownOfLightsIsDrivenToTheEndUnderEveryDmpcMethod) {
  const auto out = testing::FreshDir("health_town_lights");
  const auto compare = testing::RunCommand(kTandem + " compare " + Shipped("town.yaml") +
                                           " --methods predicted,worst-case,latest,zero-delay --quiet --no-render "
                                           "--out " +
                                           out.string());
  ASSERT_EQ(compare.exit_code, 0) << compare.output;
  for (const char* method : {"predicted", "worst-case", "latest", "zero-delay"}) {
    const nlohmann::json health = Health(out / method);
    EXPECT_EQ(health.at("platoon_collisions").get<int>(), 0) << method << ": " << health.dump();
    EXPECT_EQ(health.at("emergency_brakes").get<int>(), 0) << method << ": " << health.dump();
    EXPECT_EQ(health.at("leader_stalls").get<int>(), 0) << method << ": waiting at a red light is not a stall";
    EXPECT_EQ(health.at("route_end_vehicle"), "v1") << method << ": the end of the route";
    EXPECT_GT(health.at("traffic_capped_steps").get<int>(), 0) << method;
  }
  // The leader came to rest (at a red light) and drove on.
  bool stopped = false, moved_after = false;
  for (double speed : Speeds(out / "predicted", "v1")) {
    stopped = stopped || speed < 0.05;
    moved_after = moved_after || (stopped && speed > 5.0);
  }
  EXPECT_TRUE(stopped);
  EXPECT_TRUE(moved_after);
}

// The slowest speed of the user's vehicles whose id starts with `prefix`
// on lanes whose id starts with one of `lanes`, from SUMO's fcd.xml.
double SlowestOn(const std::filesystem::path& fcd, const std::string& prefix, const std::vector<std::string>& lanes) {
  std::istringstream in(testing::ReadFile(fcd));
  double slowest = 1e9;
  for (std::string line; std::getline(in, line);) {
    auto attribute = [&](const std::string& name) {
      const auto at = line.find(" " + name + "=\"");
      if (at == std::string::npos) return std::string();
      const auto from = at + name.size() + 3;
      return line.substr(from, line.find('"', from) - from);
    };
    if (!attribute("id").starts_with(prefix)) continue;
    const std::string lane = attribute("lane");
    if (std::none_of(lanes.begin(), lanes.end(), [&](const std::string& l) { return lane.starts_with(l); })) continue;
    slowest = std::min(slowest, std::stod(attribute("speed")));
  }
  return slowest;
}

// The tutorial's platoon crosses C2 on a minor road (B2C2 -> C2D2, state
// m) while a car every 4 s drives north through it on the major road. The
// platoon gives way (docs/method.md 2.8): its leader waits on B2C2, and no
// crossing car comes to a stop at C2. Before, the platoon forced its way
// and a crossing car stopped dead in the junction.
TEST(Health, APlatoonOnAMinorRoadGivesWayToCrossTraffic) {
  const auto dir = testing::FreshDir("health_give_way");
  const auto scenario = TutorialTown(dir);
  const auto routes = dir / "cross.rou.xml";
  std::ofstream(routes) << "<routes>\n  <route id=\"north\" edges=\"C0C1 C1C2 C2C3\"/>\n"
                           "  <flow id=\"cross\" route=\"north\" begin=\"0\" end=\"400\" period=\"4\" "
                           "departSpeed=\"max\" departLane=\"best\"/>\n</routes>\n";
  const auto out = dir / "out";
  const auto run = testing::RunCommand(kTandem + " run " + scenario.string() + " --set 'sumo.route_files=[" +
                                       routes.string() + "]' --quiet --no-render --strict --out " + out.string());
  const nlohmann::json health = Health(out);
  EXPECT_EQ(run.exit_code, 0) << run.output << health.dump();
  EXPECT_EQ(health.at("background_collisions").get<int>(), 0) << health.dump();
  const std::vector<std::string> lanes = StepsColumn(out, "v1", "lane");
  const std::vector<double> speeds = Speeds(out, "v1");
  bool waited = false;
  for (std::size_t k = 0; k < lanes.size() && k < speeds.size(); ++k) {
    waited = waited || (lanes[k].starts_with("B2C2") && speeds[k] < 0.05);
  }
  EXPECT_TRUE(waited) << "the leader gave way on B2C2";
  EXPECT_GT(SlowestOn(out / "fcd.xml", "cross", {"C1C2", ":C2"}), 1.0) << "no crossing car stopped for the platoon";
}

// A platoon of 12 is longer than the town's green phases: a light turns
// red with half the platoon over the line. The followers behind stop at it,
// none drives over red, and they rejoin at the road's pace (docs/method.md
// 2.8). Before, 13 followers ran red lights, counted nowhere.
TEST(Health, APlatoonSplitByALightStopsThereAndRejoinsAtTheRoadsPace) {
  const auto out = testing::FreshDir("health_town_split");
  const auto scenario = out / "town12.yaml";
  ASSERT_EQ(testing::RunCommand(kTandem + " init --net " +
                                (testing::SourceDir() / "sumo_networks/town/town.net.xml").string() +
                                " --vehicles 12 --out " + scenario.string())
                .exit_code,
            0);
  const auto run = testing::RunCommand(kTandem + " run " + scenario.string() + " --quiet --no-render --strict --out " +
                                       (out / "run").string());
  const nlohmann::json health = Health(out / "run");
  EXPECT_EQ(run.exit_code, 0) << run.output << health.dump();
  EXPECT_EQ(health.at("red_light_violations").get<int>(), 0) << health.dump();
  EXPECT_EQ(health.at("platoon_collisions").get<int>(), 0) << health.dump();
  EXPECT_GT(health.at("platoon_splits").get<int>(), 0) << health.dump();
  // A follower stood at a light while its predecessor drove on, and never
  // raced: no member faster than the town's 13.89 m/s.
  bool split = false;
  double fastest = 0.0;
  std::vector<std::vector<double>> speeds;
  for (int v = 1; v <= 12; ++v) {
    std::string id = "v";
    id += std::to_string(v);
    speeds.push_back(Speeds(out / "run", id));
  }
  for (std::size_t v = 1; v < speeds.size(); ++v) {
    const std::vector<double>& own = speeds[v];
    const std::vector<double>& ahead = speeds[v - 1];
    for (std::size_t k = 0; k < own.size() && k < ahead.size(); ++k) {
      split = split || (own[k] < 0.05 && ahead[k] > 5.0);
      fastest = std::max(fastest, own[k]);
    }
  }
  EXPECT_TRUE(split);
  EXPECT_LE(fastest, 13.89 + 0.1);
}

}  // namespace
}  // namespace tandem
