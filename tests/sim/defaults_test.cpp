// One source for every default: a scenario that leaves a field out gets the
// controllers' and the network's own defaults (the scenario module cannot
// include them, so this test proves that they agree).
#include <gtest/gtest.h>

#include "control/dmpc.h"
#include "control/path_cacc.h"
#include "control/ploeg_cacc.h"
#include "network/rpnc_config.h"
#include "scenario/scenario.h"
#include "sim/platoon/dmpc_platoon.h"

namespace tandem::sim {
namespace {

TEST(Defaults, TheScenarioGivesTheDmpcItsOwnDefaults) {
  const control::DmpcParams of_scenario = DmpcParamsOf(Scenario{});
  const control::DmpcParams own;
  EXPECT_EQ(of_scenario.step_length_s, own.step_length_s);
  EXPECT_EQ(of_scenario.horizon_steps, own.horizon_steps);
  EXPECT_EQ(of_scenario.input_min_mps2, own.input_min_mps2);
  EXPECT_EQ(of_scenario.input_max_mps2, own.input_max_mps2);
  EXPECT_EQ(of_scenario.box_position_m, own.box_position_m);
  EXPECT_EQ(of_scenario.box_speed_mps, own.box_speed_mps);
  EXPECT_EQ(of_scenario.weight_position, own.weight_position);
  EXPECT_EQ(of_scenario.weight_speed, own.weight_speed);
  EXPECT_EQ(of_scenario.weight_input, own.weight_input);
  EXPECT_EQ(of_scenario.terminal_scale, own.terminal_scale);
  EXPECT_EQ(of_scenario.desired_gap_m, own.desired_gap_m);
  EXPECT_EQ(of_scenario.time_headway_s, own.time_headway_s);
  EXPECT_EQ(of_scenario.leader_box_mps2, own.leader_box_mps2);
  EXPECT_EQ(of_scenario.disturbance_feedback, own.disturbance_feedback);
}

TEST(Defaults, TheScenarioGivesTheNetworkItsOwnDefaults) {
  const NetworkConfig scenario;
  const network::RpncConfig own;
  EXPECT_EQ(scenario.phi, own.phi);
  EXPECT_EQ(scenario.horizon_steps, own.horizon_steps);
  EXPECT_EQ(scenario.tau_bar_steps, own.tau_bar_steps);
}

TEST(Defaults, TheScenarioGivesTheCaccsTheirOwnGains) {
  const CaccConfig cacc;
  const control::PathCaccGains path;
  EXPECT_EQ(cacc.c1, path.c1);
  EXPECT_EQ(cacc.xi, path.xi);
  EXPECT_EQ(cacc.omega_n_radps, path.omega_n_radps);
  const PloegConfig ploeg;
  const control::PloegGains gains;
  EXPECT_EQ(ploeg.headway_s, gains.headway_s);
  EXPECT_EQ(ploeg.kp, gains.kp);
  EXPECT_EQ(ploeg.kd, gains.kd);
  EXPECT_EQ(ploeg.standstill_m, gains.standstill_m);
}

}  // namespace
}  // namespace tandem::sim
