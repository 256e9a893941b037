#include "sim/parts/reference_signal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tandem::sim {
namespace {

ReferenceProfile PaperProfile() {
  ReferenceProfile p;
  p.vehicle = "v1";
  p.steps = {{10, 1.5, 0}, {40, 0.0, 5}};
  return p;
}

TEST(ReferenceSignal, StepsArePiecewiseConstant) {
  const auto u = ReferenceInputs(PaperProfile(), 60, 0.3);
  ASSERT_EQ(u.size(), 60u);
  EXPECT_EQ(u[9], 0.0);
  EXPECT_EQ(u[10], 1.5);
  EXPECT_EQ(u[39], 1.5);
  EXPECT_EQ(u[40], 0.0);
}

TEST(ReferenceSignal, AnUnannouncedStepIsUnknownUntilItHappens) {
  const auto profile = PaperProfile();
  const auto u = ReferenceInputs(profile, 60, 0.3);
  EXPECT_EQ(KnownReferenceInput(profile, 9, 1, 60, 0.3), 0.0);  // k = 9 cannot see the step at 10
  EXPECT_EQ(KnownReferenceInput(profile, 10, 0, 60, 0.3), 1.5);
}

TEST(ReferenceSignal, AnAnnouncedStepIsKnownAhead) {
  const auto profile = PaperProfile();
  const auto u = ReferenceInputs(profile, 60, 0.3);
  EXPECT_EQ(KnownReferenceInput(profile, 34, 6, 60, 0.3), 1.5);  // announced at 35
  EXPECT_EQ(KnownReferenceInput(profile, 35, 5, 60, 0.3), 0.0);
  EXPECT_EQ(KnownReferenceInput(profile, 35, 4, 60, 0.3), 1.5);
}

TEST(ReferenceSignal, SinusoidIntegratesToTheSpeedAmplitude) {
  ReferenceProfile p;
  p.kind = ReferenceKind::kSinusoid;
  p.amplitude_mps = 10.0 / 3.6;
  p.frequency_hz = 0.2;
  const double dt = 0.01;
  const auto u = ReferenceInputs(p, 500, dt);
  double speed = 0.0;
  double peak = 0.0;
  for (double a : u) {
    speed += a * dt;
    peak = std::max(peak, std::abs(speed));
  }
  EXPECT_NEAR(peak, p.amplitude_mps, 0.01);
}

}  // namespace
}  // namespace tandem::sim
