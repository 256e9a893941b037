// The leader in traffic (docs/method.md 2.8): the reference is lowered only
// where it has to be, and a leader that follows the capped inputs never
// passes the point where it must be at rest.
#include "control/traffic_cap.h"

#include <gtest/gtest.h>

namespace tandem::control {
namespace {

TrafficCapParams Params() { return {0.3, 2.0, 4.0, 2.0, -4.0}; }

// Follows `inputs` from speed v and returns the distance driven and the
// final speed.
std::pair<double, double> Drive(double v, const std::vector<double>& inputs, double t) {
  double s = 0.0;
  for (double u : inputs) {
    s += v * t + u * t * t / 2.0;
    v += u * t;
  }
  return {s, v};
}

TEST(TrafficCap, AFarObstacleLeavesTheReferenceAsItWas) {
  EXPECT_FALSE(CapReferenceInputs(25.0, {0.0, 0.0, 0.0, 0.0, 0.0}, {500.0, 0.0}, Params()).has_value());
  EXPECT_FALSE(CapReferenceInputs(25.0, {0.0, 0.0, 0.0}, {40.0, 25.0, true}, Params()).has_value())
      << "a vehicle ahead as fast as the leader, 40 m away, brakes no harder than the leader can";
  EXPECT_TRUE(CapReferenceInputs(25.0, {0.0, 0.0, 0.0}, {40.0, 25.0, false}, Params()).has_value())
      << "a stop line 40 m ahead of 25 m/s is not";
}

// A turn limited to 6.5 m/s, 30 m ahead of 14 m/s: the leader arrives at
// the limit (braking at 2 m/s^2) and stays below it once there; a limit
// above its speed leaves the reference alone.
TEST(TrafficCap, ASlowerLaneAheadIsReachedAtItsLimit) {
  const TrafficCapParams params = Params();
  EXPECT_FALSE(CapForSpeedLimit(10.0, {0.0, 0.0, 0.0}, 20.0, 13.9, params).has_value());
  double v = 14.0, distance = 30.0;
  for (int k = 0; k < 60; ++k) {
    const auto capped = CapForSpeedLimit(v, std::vector<double>(10, 1.0), distance, 6.5, params);
    const double u = capped ? capped->front() : 1.0;
    EXPECT_GE(u, params.input_min_mps2);
    const double s = v * params.step_s + u * params.step_s * params.step_s / 2.0;
    v += u * params.step_s;
    distance -= s;
    if (distance <= 0.0) {
      EXPECT_LE(v, 6.5 + 1e-9) << "past the limit's start at step " << k;
    }
  }
  EXPECT_NEAR(v, 6.5, 1e-9) << "on the slower lane, at its limit";
}

TEST(TrafficCap, ARedLightAheadIsApproachedAtComfortableBrakingAndNeverPassed) {
  // 14 m/s, a stop line 60 m ahead: 14^2 / (2 * 2) = 49 m to stop, 58 m of room.
  const TrafficCapParams params = Params();
  double v = 14.0, distance = 60.0;
  bool capped_once = false;
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> reference(10, 0.0);
    const auto capped = CapReferenceInputs(v, reference, {distance, 0.0}, params);
    const double u = capped ? capped->front() : 0.0;
    capped_once = capped_once || capped.has_value();
    EXPECT_GE(u, params.input_min_mps2 - 1e-12);
    const auto [driven, speed] = Drive(v, {u}, params.step_s);
    distance -= driven;
    v = std::max(0.0, speed);
    ASSERT_GE(distance, params.standstill_gap_m - 1e-6) << "passed the stop point at step " << k;
  }
  EXPECT_TRUE(capped_once);
  EXPECT_LT(v, 1e-9) << "at rest before the line";
  EXPECT_LT(distance, params.standstill_gap_m + 1.0) << "and close to it, not far short";
}

TEST(TrafficCap, ASlowVehicleAheadIsFollowedAtItsSpeed) {
  // A truck at 10 m/s, 30 m ahead of a leader at 20 m/s whose reference
  // holds 20 m/s.
  const TrafficCapParams params = Params();
  double v = 20.0, gap = 30.0;
  for (int k = 0; k < 400; ++k) {
    const auto capped = CapReferenceInputs(v, std::vector<double>(10, 0.0), {gap, 10.0, true}, params);
    const double u = capped ? capped->front() : 0.0;
    const auto [driven, speed] = Drive(v, {u}, params.step_s);
    gap += 10.0 * params.step_s - driven;
    v = speed;
    ASSERT_GT(gap, params.standstill_gap_m) << "step " << k;
  }
  EXPECT_NEAR(v, 10.0, 0.2) << "the truck's speed";
}

}  // namespace
}  // namespace tandem::control
