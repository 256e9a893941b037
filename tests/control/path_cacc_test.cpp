#include "control/path_cacc.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/vehicle_model.h"

namespace tandem::control {
namespace {

TEST(PathCacc, AtTheDesiredGapWithEqualSpeedsItCopiesTheCommonAcceleration) {
  PathCaccInputs in;
  in.position_m = 85.0;
  in.predecessor_position_m = 100.0;
  in.predecessor_length_m = 5.0;
  in.speed_mps = in.predecessor_speed_mps = in.leader_speed_mps = 25.0;
  in.predecessor_accel_mps2 = in.leader_accel_mps2 = 1.2;
  EXPECT_NEAR(PathCaccAcceleration(PathCaccGains{}, in, 10.0), 1.2, 1e-12);
}

TEST(PathCacc, TooFarBehindAccelerates) {
  PathCaccInputs in;
  in.position_m = 80.0;  // 5 m further back than desired
  in.predecessor_position_m = 100.0;
  in.predecessor_length_m = 5.0;
  in.speed_mps = in.predecessor_speed_mps = in.leader_speed_mps = 25.0;
  const PathCaccGains gains;
  // Only the spacing term acts: -wn^2 * e with e = -5.
  EXPECT_NEAR(PathCaccAcceleration(gains, in, 10.0), gains.omega_n_radps * gains.omega_n_radps * 5.0, 1e-12);
}

// Exact model as the plant (this test does not run SUMO): from a 5 m spacing
// error, the closed loop settles to the desired gap.
TEST(PathCacc, ClosedLoopOnTheExactModelSettlesToTheDesiredGap) {
  const DoubleIntegrator model(0.1);
  VehicleState leader{100.0, 20.0};
  VehicleState follower{80.0, 20.0};
  for (int k = 0; k < 2000; ++k) {
    PathCaccInputs in;
    in.position_m = follower.position_m;
    in.speed_mps = follower.speed_mps;
    in.predecessor_position_m = leader.position_m;
    in.predecessor_length_m = 5.0;
    in.predecessor_speed_mps = in.leader_speed_mps = leader.speed_mps;
    const double u = PathCaccAcceleration(PathCaccGains{}, in, 10.0);
    leader = model.Step(leader, 0.0);
    follower = model.Step(follower, u);
  }
  EXPECT_NEAR(leader.position_m - 5.0 - follower.position_m, 10.0, 1e-3);
  EXPECT_NEAR(follower.speed_mps, 20.0, 1e-3);
}

}  // namespace
}  // namespace tandem::control
