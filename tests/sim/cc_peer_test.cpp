// Peer tests against a controller nobody here wrote: SUMO's own CC
// car-following model, which holds Plexe's PATH and Ploeg CACCs. The same
// platoon is driven by SUMO's CC model (through libsumo, its parameters set
// on the vehicles, fed with Plexe's timing: the predecessor's and the
// leader's current speed and the acceleration they applied over the last
// step) and by Tandem's cacc-ideal and ploeg-ideal; every vehicle's
// trajectory agrees to 1e-9 m.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "scenario/scenario_loader.h"
#include "sim/parts/platoon_members.h"
#include "sim/run.h"
#include "sim/sumo/sumo_session.h"
#include "test_support.h"

namespace tandem::sim {
namespace {

using Trajectories = std::vector<std::vector<double>>;  // [k][vehicle]: route position

std::string Number(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// speed:acceleration:x:y:time:controller acceleration:vx:vy:angle, as
// Plexe's ParBuffer reads PAR_PRECEDING/LEADER_SPEED_AND_ACCELERATION.
std::string SpeedAndAcceleration(double speed_mps, double accel_mps2) {
  return Number(speed_mps) + ":" + Number(accel_mps2) + ":0:0:0:" + Number(accel_mps2) + ":0:0:0";
}

void SetController(SumoSession& session, const Scenario& scenario, const std::string& id, control::Method method) {
  const bool ploeg = method == control::Method::kPloegIdeal;
  auto set = [&](const std::string& key, const std::string& value) {
    session.SetParameter(id, "carFollowModel." + key, value);
  };
  set("ccac", ploeg ? "4" : "2");  // Plexe's CACC or PLOEG
  set("ccsp", Number(scenario.control.desired_gap_m));
  set("ccc1", Number(scenario.cacc.c1));
  set("ccxi", Number(scenario.cacc.xi));
  set("ccon", Number(scenario.cacc.omega_n_radps));
  set("ccph", Number(scenario.ploeg.headway_s));
  set("ccpkp", Number(scenario.ploeg.kp));
  set("ccpkd", Number(scenario.ploeg.kd));
  set("ccumin", Number(scenario.control.input_bounds.min_mps2));
  set("ccumax", Number(scenario.control.input_bounds.max_mps2));
  set("ccds", "100");  // a cruise speed the CC model never caps at
}

// The platoon on SUMO's CC model: the leader commanded with its reference,
// the followers left to the CC model.
Trajectories RunOnSumosCcModel(const Scenario& scenario, control::Method method, const std::filesystem::path& dir) {
  const auto types = dir / "cc_types.add.xml";
  std::ofstream(types) << "<additional>\n  <vType id=\"tandem_cc_base\" carFollowModel=\"CC\" lanesCount=\"3\" "
                          "tauEngine=\"0\" minGap=\"0\" accel=\"20\" decel=\"20\" emergencyDecel=\"20\" "
                          "maxSpeed=\"100\" sigma=\"0\" speedFactor=\"1\" speedDev=\"0\"/>\n</additional>\n";
  SumoOptions options;
  options.network_file = scenario.sumo.network_file;
  options.step_length_s = scenario.step_length_s;
  options.additional_files = {types};
  options.log_file = dir / "sumo.log";
  options.quiet = true;
  SumoSession session(options);
  const std::vector<Member> members = PlatoonMembers(scenario);
  session.AddRoute("peer_route", scenario.sumo.route_edges);
  for (const Member& m : members) {
    const std::string type = "peer_" + m.spec->id;
    session.AddVehicleType({type, m.spec->length_m, m.is_leader() ? "DEFAULT_VEHTYPE" : "tandem_cc_base"});
    session.AddVehicle({m.spec->id,
                        "peer_route",
                        type,
                        m.platoon->lane,
                        m.spec->initial_position_m,
                        m.spec->initial_speed_mps,
                        m.is_leader(),
                        false,
                        {}});
  }
  session.Step();
  for (const Member& m : members) {
    if (!m.is_leader()) SetController(session, scenario, m.spec->id, method);
  }
  Trajectories positions;
  std::vector<double> speeds(members.size()), last_speeds(members.size()), accels(members.size(), 0.0);
  for (std::size_t i = 0; i < members.size(); ++i) last_speeds[i] = members[i].spec->initial_speed_mps;
  for (int k = 0; k < scenario.steps; ++k) {
    std::vector<double> now;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const SumoVehicleReading r = session.ReadVehicle(members[i].spec->id);
      now.push_back(members[i].spec->initial_position_m + r.odometer_m);
      speeds[i] = r.speed_mps;
      if (k > 0) accels[i] = (speeds[i] - last_speeds[i]) / scenario.step_length_s;
    }
    positions.push_back(now);
    for (std::size_t i = 0; i < members.size(); ++i) {
      const Member& m = members[i];
      if (m.is_leader()) {
        session.CommandAcceleration(m.spec->id, speeds[i], m.reference.InputAt(k));
        continue;
      }
      const std::size_t pred = *m.predecessor;
      const std::size_t lead = m.leader;
      session.SetParameter(m.spec->id, "carFollowModel.ccpsa", SpeedAndAcceleration(speeds[pred], accels[pred]));
      session.SetParameter(m.spec->id, "carFollowModel.cclsa", SpeedAndAcceleration(speeds[lead], accels[lead]));
    }
    last_speeds = speeds;
    session.Step();
  }
  return positions;
}

Trajectories RunOnTandem(const Scenario& scenario, control::Method method, const std::filesystem::path& dir) {
  RunOptions options;
  options.method = method;
  options.out_dir = dir / "tandem";
  options.show_progress = false;
  RunScenario(scenario, options);
  const auto rows = testing::ReadCsv(options.out_dir / "steps.csv");
  const std::size_t vehicles = VehicleIds(scenario).size();
  Trajectories positions(static_cast<std::size_t>(scenario.steps));
  for (std::size_t r = 0; r < rows.size(); ++r) positions[r / vehicles].push_back(std::stod(rows[r].at("position_m")));
  return positions;
}

Scenario Load(const std::string& name) { return LoadScenario(testing::SourceDir() / "scenarios" / name); }

// The platoon starts off its spacing, so that every term of the laws acts.
Scenario WithStartErrors() {
  Scenario scenario = Load("quickstart.yaml");
  auto& vehicles = scenario.platoons.front().vehicles;
  vehicles[1].initial_position_m -= 3.0;
  vehicles[1].initial_speed_mps += 1.5;
  vehicles[2].initial_position_m -= 1.0;
  vehicles[2].initial_speed_mps -= 1.0;
  return scenario;
}

void ExpectSameTrajectories(const Scenario& scenario, control::Method method) {
  const auto dir = testing::FreshDir("cc_peer_" + scenario.name + "_" + control::MethodName(method));
  const Trajectories sumo = RunOnSumosCcModel(scenario, method, dir);
  const Trajectories tandem = RunOnTandem(scenario, method, dir);
  ASSERT_EQ(sumo.size(), tandem.size());
  double worst_m = 0.0;
  double spread_m = 0.0;  // how far the followers move off a rigid platoon: the test has teeth
  for (std::size_t k = 0; k < sumo.size(); ++k) {
    ASSERT_EQ(sumo[k].size(), tandem[k].size());
    for (std::size_t v = 0; v < sumo[k].size(); ++v) {
      worst_m = std::max(worst_m, std::abs(sumo[k][v] - tandem[k][v]));
      const double moved = (tandem[k][v] - tandem[0][v]) - (tandem[k][0] - tandem[0][0]);
      spread_m = std::max(spread_m, std::abs(moved));
    }
  }
  EXPECT_LE(worst_m, 1e-9) << scenario.name << " " << control::MethodName(method);
  EXPECT_GT(spread_m, 0.1) << "the followers must move relative to the leader";
}

TEST(CcPeer, CaccIdealEqualsSumosCcModelOnThePaperScenario) {
  ExpectSameTrajectories(Load("paper.yaml"), control::Method::kCaccIdeal);
}
TEST(CcPeer, CaccIdealEqualsSumosCcModelOnTheSinusoid) {
  ExpectSameTrajectories(Load("sinusoid.yaml"), control::Method::kCaccIdeal);
}
TEST(CcPeer, CaccIdealEqualsSumosCcModelFromAStartWithErrors) {
  ExpectSameTrajectories(WithStartErrors(), control::Method::kCaccIdeal);
}
TEST(CcPeer, PloegIdealEqualsSumosCcModelOnThePaperScenario) {
  ExpectSameTrajectories(Load("paper.yaml"), control::Method::kPloegIdeal);
}
TEST(CcPeer, PloegIdealEqualsSumosCcModelOnTheSinusoid) {
  ExpectSameTrajectories(Load("sinusoid.yaml"), control::Method::kPloegIdeal);
}
TEST(CcPeer, PloegIdealEqualsSumosCcModelFromAStartWithErrors) {
  ExpectSameTrajectories(WithStartErrors(), control::Method::kPloegIdeal);
}

}  // namespace
}  // namespace tandem::sim
