// SUMO as the plant: a vehicle driven with a random bounded input sequence
// must follow x_{k+1} = A x_k + B u_k (docs/method.md 2.1 and 3) to SUMO's
// numerical precision.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/rng.h"
#include "core/vehicle_model.h"
#include "sim/sumo/sumo_session.h"
#include "test_support.h"

namespace tandem::sim {
namespace {

// Tolerances. SUMO's ballistic update computes pos += T (v + v') / 2 and
// v' = v + T u in double precision, the same arithmetic as the model in a
// different order, so the two differ only by rounding: a few ulp of the
// position (about 1e-13 m at 1 km) per step, accumulated over 300 steps.
// 1e-9 m and 1e-11 m/s leave a wide margin over that and are still eight
// orders of magnitude below anything a controller could notice; a wrong
// update rule (Euler instead of ballistic, or setAcceleration) misses by
// centimetres to metres.
constexpr double kPositionToleranceM = 1e-9;
constexpr double kSpeedToleranceMps = 1e-11;

// A session on the highway with one 5 m car, "ego", inserted at 100 m.
std::unique_ptr<SumoSession> OpenWithEgo(double step_s, double speed_mps, const std::string& test_name) {
  SumoOptions options;
  options.network_file = testing::SourceDir() / "sumo_networks/highway/highway.net.xml";
  options.step_length_s = step_s;
  options.log_file = testing::FreshDir(test_name) / "sumo.log";
  auto session = std::make_unique<SumoSession>(options);
  session->AddRoute("r", {"hw"});
  session->AddVehicleType({"car", 5.0});
  session->AddVehicle({"ego", "r", "car", 0, 100.0, speed_mps, true, false, {}});
  session->Step();
  return session;
}

TEST(SumoKinematics, BallisticSumoMatchesTheExactModel) {
  constexpr double kStepS = 0.3;
  constexpr int kSteps = 300;
  auto owned_session = OpenWithEgo(kStepS, 25.0, "kinematics");
  SumoSession& session = *owned_session;
  ASSERT_TRUE(session.HasVehicle("ego"));

  const DoubleIntegrator model(kStepS);
  VehicleState expected{100.0, 25.0};
  Rng rng = MakeRng(2024, RngStream::kTest);
  double max_position_error_m = 0.0;
  double max_speed_error_mps = 0.0;
  for (int k = 0; k < kSteps; ++k) {
    const SumoVehicleReading reading = session.ReadVehicle("ego");
    const double position_m = 100.0 + reading.odometer_m;
    max_position_error_m = std::max(max_position_error_m, std::abs(position_m - expected.position_m));
    max_position_error_m = std::max(max_position_error_m, std::abs(reading.lane_position_m - expected.position_m));
    max_speed_error_mps = std::max(max_speed_error_mps, std::abs(reading.speed_mps - expected.speed_mps));

    // Uniform in [-4, 4]; the sign flips when the speed nears 5 or 38 m/s so
    // that the vehicle neither stops (SUMO cannot reverse) nor leaves the
    // 20 km road.
    double u = rng.Uniform(-4.0, 4.0);
    if ((expected.speed_mps < 5.0 && u < 0.0) || (expected.speed_mps > 38.0 && u > 0.0)) u = -u;
    const double applied = session.CommandAcceleration("ego", reading.speed_mps, u);
    ASSERT_EQ(applied, u);
    session.Step();
    expected = model.Step(expected, u);
  }
  EXPECT_LT(max_position_error_m, kPositionToleranceM);
  EXPECT_LT(max_speed_error_mps, kSpeedToleranceMps);
  RecordProperty("max_position_error_m", std::to_string(max_position_error_m));
  RecordProperty("max_speed_error_mps", std::to_string(max_speed_error_mps));
  std::printf("max |position error| = %.3g m, max |speed error| = %.3g m/s over %d steps\n", max_position_error_m,
              max_speed_error_mps, kSteps);
}

TEST(SumoKinematics, SpeedBelowZeroIsClampedAndReported) {
  auto owned_session = OpenWithEgo(0.5, 1.0, "kinematics_clamp");
  SumoSession& session = *owned_session;
  const double applied = session.CommandAcceleration("ego", 1.0, -4.0);
  EXPECT_DOUBLE_EQ(applied, -2.0);  // from 1 m/s to 0 in 0.5 s
  session.Step();
  EXPECT_DOUBLE_EQ(session.ReadVehicle("ego").speed_mps, 0.0);
}

}  // namespace
}  // namespace tandem::sim
