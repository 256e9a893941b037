// End-to-end runs of a scenario on SUMO, through libsumo and through TraCI.
#include "sim/run.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "core/errors.h"
#include "scenario/scenario_loader.h"
#include "sim/sumo/sumo_session.h"
#include "test_support.h"

extern char** environ;

namespace tandem::sim {
namespace {

Scenario Quickstart() { return LoadScenario(testing::SourceDir() / "scenarios/quickstart.yaml"); }

// The oracle CACC: runs that test the plant, not a controller, need a
// platoon that keeps its gaps on every shipped road.
RunOptions OptionsFor(const std::filesystem::path& out) {
  RunOptions options;
  options.method = control::Method::kCaccOracle;
  options.out_dir = out;
  options.show_progress = false;
  return options;
}

struct FcdEntry {
  double x_m, y_m, speed_mps, lane_position_m;
  std::string lane;
};

// fcd.xml as (time label, vehicle) -> entry.
std::map<std::pair<long, std::string>, FcdEntry> ReadFcd(const std::filesystem::path& path, double step_s) {
  std::map<std::pair<long, std::string>, FcdEntry> entries;
  const std::regex timestep_re(R"(<timestep time="([0-9.]+)\")");
  const std::regex vehicle_re(
      R"re(<vehicle id="([^"]+)" x="([-0-9.]+)" y="([-0-9.]+)" angle="[-0-9.]+" type="[^"]+" speed="([-0-9.]+)" pos="([-0-9.]+)" lane="([^"]+)")re");
  std::istringstream in(testing::ReadFile(path));
  std::string line;
  long step = -1;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, timestep_re)) step = std::lround(std::stod(m[1]) / step_s);
    if (std::regex_search(line, m, vehicle_re)) {
      entries[{step, m[1]}] = {std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), std::stod(m[5]), m[6]};
    }
  }
  return entries;
}

// Every shipped scenario: each steps.csv row equals SUMO's FCD entry for the
// same vehicle and time.
class ShippedScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScenario, StepsCsvMatchesSumosFcdOutput) {
  const Scenario scenario = LoadScenario(testing::SourceDir() / "scenarios" / GetParam());
  const auto out = testing::FreshDir("run_fcd_" + scenario.name);
  const RunSummary summary = RunScenario(scenario, OptionsFor(out));
  EXPECT_TRUE(summary.completed);
  // A run ends at its steps, or where the platoon reaches the end of its route.
  if (!summary.health.route_end_vehicle) {
    EXPECT_EQ(summary.steps_done, scenario.steps);
  }
  EXPECT_TRUE(summary.collisions.empty());

  const std::size_t vehicles = VehicleIds(scenario).size();
  const auto rows = testing::ReadCsv(out / "steps.csv");
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(summary.steps_done) * vehicles);
  const auto fcd = ReadFcd(out / "fcd.xml", scenario.step_length_s);
  // FCD is written with --precision 6: six decimals, so half a unit of 1e-6.
  constexpr double kFcdRounding = 5.1e-7;
  for (const auto& row : rows) {
    const long label = std::lround(std::stod(row.at("sumo_time_s")) / scenario.step_length_s);
    const auto found = fcd.find({label, row.at("vehicle")});
    ASSERT_NE(found, fcd.end()) << "no FCD entry at " << row.at("sumo_time_s") << " for " << row.at("vehicle");
    ASSERT_NEAR(std::stod(row.at("x_m")), found->second.x_m, kFcdRounding);
    ASSERT_NEAR(std::stod(row.at("y_m")), found->second.y_m, kFcdRounding);
    ASSERT_NEAR(std::stod(row.at("speed_mps")), found->second.speed_mps, kFcdRounding);
    ASSERT_NEAR(std::stod(row.at("lane_position_m")), found->second.lane_position_m, kFcdRounding);
    ASSERT_EQ(row.at("lane"), found->second.lane);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ShippedScenario, ::testing::ValuesIn(testing::RunnableScenarioFiles()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name = param_info.param.substr(0, param_info.param.find('.'));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(Run, CaccFollowersTrackTheLeaderWithoutCollision) {
  const auto out = testing::FreshDir("run_cacc");
  const RunSummary summary = RunScenario(Quickstart(), OptionsFor(out));
  ASSERT_EQ(summary.vehicles.size(), 3u);
  EXPECT_TRUE(summary.collisions.empty());
  for (const auto& v : summary.vehicles) {
    if (v.is_leader) continue;
    EXPECT_GT(v.min_gap_m, 9.0) << v.id;
    EXPECT_LT(v.max_abs_spacing_error_m, 1.0) << v.id;
  }
  // The leader follows its reference exactly, so its measure is zero.
  EXPECT_NEAR(summary.vehicles[0].cost, 0.0, 1e-9);
  const auto json = nlohmann::json::parse(testing::ReadFile(out / "summary.json"));
  EXPECT_EQ(json.at("method"), "cacc-oracle");
  EXPECT_EQ(json.at("steps"), 100);
  EXPECT_EQ(json.at("vehicles").size(), 3u);
  EXPECT_EQ(json.at("collisions"), 0);
  EXPECT_GT(json.at("real_time_factor").get<double>(), 0.0);
}

TEST(Run, SameSeedGivesByteIdenticalSteps) {
  const auto a = testing::FreshDir("run_same_a");
  const auto b = testing::FreshDir("run_same_b");
  RunScenario(Quickstart(), OptionsFor(a));
  RunScenario(Quickstart(), OptionsFor(b));
  EXPECT_EQ(testing::ReadFile(a / "steps.csv"), testing::ReadFile(b / "steps.csv"));
}

TEST(Run, CollisionsAreDetectedAndCounted) {
  Scenario scenario = Quickstart();
  // A leader that brakes at the input bound for 4 s, and followers told to
  // keep a negative gap: they drive into it.
  scenario.references[0].steps = {{5, -4.0, 0}, {18, 0.0, 0}};
  scenario.control.desired_gap_m = -8.0;
  const auto out = testing::FreshDir("run_collision");
  const RunSummary summary = RunScenario(scenario, OptionsFor(out));
  EXPECT_FALSE(summary.collisions.empty());
  const auto json = nlohmann::json::parse(testing::ReadFile(out / "summary.json"));
  EXPECT_EQ(json.at("collisions").get<std::size_t>(), summary.collisions.size());
}

// A sumo server for TraCI on a free loopback port.
class SumoServer {
 public:
  SumoServer(const Scenario& scenario, const std::filesystem::path& out, std::vector<std::string> extra = {}) {
    port_ = testing::FreeLoopbackPort();
    SumoOptions options;
    options.network_file = scenario.sumo.network_file;
    options.step_length_s = scenario.step_length_s;
    options.fcd_output = out / "fcd.xml";
    options.log_file = out / "sumo.log";
    std::vector<std::string> args = {SUMO_BINARY};
    for (const auto& a : SumoArguments(options)) args.push_back(a);
    args.insert(args.end(), {"--remote-port", std::to_string(port_)});
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, SUMO_BINARY, nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
  }
  ~SumoServer() {
    if (pid_ > 0) {
      int status = 0;
      waitpid(pid_, &status, 0);
    }
  }
  int port() const { return port_; }
  void Kill() const {
    if (pid_ > 0) kill(pid_, SIGKILL);
  }
  bool started() const { return pid_ > 0; }

 private:
  int port_{0};
  pid_t pid_{-1};
};

TEST(Run, TraciGivesTheSameStepsAsLibsumo) {
  const Scenario scenario = Quickstart();
  for (control::Method method : {control::Method::kCacc, control::Method::kPredicted}) {
    const auto embedded = testing::FreshDir("run_libsumo_" + control::MethodName(method));
    RunOptions local = OptionsFor(embedded);
    local.method = method;
    RunScenario(scenario, local);

    const auto remote = testing::FreshDir("run_traci_" + control::MethodName(method));
    SumoServer server(scenario, remote);
    ASSERT_TRUE(server.started());
    RunOptions options = OptionsFor(remote);
    options.method = method;
    options.traci_port = server.port();
    const RunSummary summary = RunScenario(scenario, options);
    EXPECT_EQ(summary.sumo_backend, "traci");
    EXPECT_EQ(testing::ReadFile(embedded / "steps.csv"), testing::ReadFile(remote / "steps.csv"))
        << control::MethodName(method);
  }
}

TEST(Run, ADroppedTraciConnectionEndsClearlyAndKeepsTheOutputs) {
  Scenario scenario = Quickstart();
  // Standing vehicles and a run far longer than the test: it can only end
  // because the server dies.
  scenario.steps = 10'000'000;
  scenario.references.clear();
  for (auto& v : scenario.platoons[0].vehicles) v.initial_speed_mps = 0.0;
  const auto out = testing::FreshDir("run_traci_drop");
  SumoServer server(scenario, out);
  ASSERT_TRUE(server.started());
  RunOptions options = OptionsFor(out);
  options.traci_port = server.port();
  // Kill the server once the run is under way: when steps.csv holds rows.
  const auto steps_csv = out / "steps.csv";
  std::thread killer([&server, steps_csv] {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      std::error_code ignored;
      if (std::filesystem::file_size(steps_csv, ignored) > 4096 && !ignored) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    server.Kill();
  });
  try {
    RunScenario(scenario, options);
    ADD_FAILURE() << "expected the run to fail when SUMO dropped the connection";
  } catch (const RuntimeFailure& failure) {
    EXPECT_NE(std::string(failure.what()).find("SUMO failed while"), std::string::npos) << failure.what();
  }
  killer.join();
  const auto rows = testing::ReadCsv(out / "steps.csv");
  EXPECT_GT(rows.size(), 0u);
  EXPECT_EQ(rows.size() % 3, 0u) << "a step's rows are written whole";
  const auto json = nlohmann::json::parse(testing::ReadFile(out / "summary.json"));
  EXPECT_FALSE(json.at("completed").get<bool>());
  EXPECT_EQ(json.at("steps").get<std::size_t>() * 3, rows.size());
  EXPECT_FALSE(json.at("failure").get<std::string>().empty());
}

}  // namespace
}  // namespace tandem::sim
