// The safety brake (docs/method.md 2.6b): what a follower counts on of its
// predecessor, and that a follower which brakes by it keeps its margin
// against any predecessor that keeps its promises (the sound reading).
#include "control/safety_brake.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/rng.h"

namespace tandem::control {
namespace {

constexpr double kStep = 0.3;
constexpr double kUMin = -4.0;
constexpr double kUMax = 4.0;

SafetyBrakeParams Params() { return {kStep, kUMin, kSafetyMarginM}; }

// A plan sent at `sent`, each input but the first (applied as it is sent) in the same box.
Message Promise(int sent, std::vector<double> plan, double box) {
  Message m;
  m.sent_step = sent;
  m.plan = std::move(plan);
  m.box.assign(m.plan.size(), box);
  m.box[0] = 0.0;
  return m;
}

SafetyView View(double gap, double own, double ahead, std::vector<double> lowest) {
  return {gap, own, ahead, std::move(lowest)};
}

// One step of the plant: the exact model, at rest once at rest.
struct Car {
  double position{}, speed{};
  void Step(double accel) {
    if (speed + accel * kStep >= 0.0) {
      position += speed * kStep + accel * kStep * kStep / 2.0;
      speed += accel * kStep;
    } else {
      position += speed * speed / (2.0 * -accel);
      speed = 0.0;
    }
  }
};

TEST(SafetyBrake, ThePredecessorsPromisesCountWhileItKeepsThem) {
  const Message m = Promise(10, {0.0, 1.0, 1.0, 1.0, -4.5}, 0.5);
  // At step 12 it was seen applying 0.6 over step 11, inside its box [0.5, 1.5].
  const std::vector<double> kept = PredecessorLowestInputs(m, 12, 0.6, kUMin, false);
  EXPECT_EQ(kept, (std::vector<double>{0.5, 0.5, kUMin, 0.0}))
      << "steps 12..14, never below the bound; then a step no harder than it brakes now (not at all), "
         "its limit after that";
  EXPECT_EQ(PredecessorLowestInputs(m, 12, 0.6, kUMin, true), (std::vector<double>{0.5, 0.5, kUMin}))
      << "sound: its limit right where the promises end";
  // Seen braking at -2 over step 11: it broke its promise, so none of them counts.
  const std::vector<double> broken = PredecessorLowestInputs(m, 12, -2.0, kUMin, false);
  EXPECT_EQ(broken, (std::vector<double>{-2.0})) << "as hard as it is seen braking, for a step";
  EXPECT_TRUE(PredecessorLowestInputs(m, 12, -2.0, kUMin, true).empty());
  EXPECT_EQ(PredecessorLowestInputs(m, 20, 0.0, kUMin, false), (std::vector<double>{0.0}))
      << "a message past its horizon promises nothing";
}

TEST(SafetyBrake, APlanThatKeepsTheMarginIsLeftAlone) {
  const std::vector<double> cruising =
      PredecessorLowestInputs(Promise(10, {0, 0, 0, 0, 0}, 0.0), 12, 0.0, kUMin, false);
  EXPECT_FALSE(SafetyBrake(View(10.0, 25.0, 25.0, cruising), 1.5, Params()).has_value());
  EXPECT_FALSE(SafetyBrake(View(10.0, 25.0, 25.0, cruising), kUMin, Params()).has_value())
      << "the hardest braking is never lowered";
}

TEST(SafetyBrake, AFollowerClosingOnABrakingPredecessorBrakesJustEnough) {
  // 25 m/s behind 20 m/s that brakes at -4 (seen, and nothing promised),
  // 34 m apart: braking at the limit from now leaves 5.9 m at rest, a step
  // more at 25 m/s would leave none.
  const SafetyView view = View(34.0, 25.0, 20.0, {});
  const std::optional<double> braked = SafetyBrake(view, 0.0, Params());
  ASSERT_TRUE(braked.has_value());
  EXPECT_LT(*braked, 0.0);
  EXPECT_GT(*braked, kUMin) << "this one can still be met without braking at the limit";
  EXPECT_NEAR(SmallestGapAhead(view, *braked, Params()), kSafetyMarginM, 1e-3) << "the largest input that keeps it";
  EXPECT_EQ(SafetyBrake(View(3.0, 25.0, 15.0, {}), 0.0, Params()), kUMin)
      << "where nothing keeps the margin it brakes as hard as it can";
}

TEST(SafetyBrake, InAnOutageTheSoundReadingAllowsNoClosingInOnATightGap) {
  // Nothing promised, the predecessor not braking: 25 m/s, 10 m apart.
  const Message old = Promise(0, {0, 0, 0, 0, 0}, 0.0);
  const SafetyView emergency = View(10.0, 25.0, 25.0, PredecessorLowestInputs(old, 20, 0.0, kUMin, false));
  const SafetyView sound = View(10.0, 25.0, 25.0, PredecessorLowestInputs(old, 20, 0.0, kUMin, true));
  EXPECT_FALSE(SafetyBrake(emergency, 1.5, Params()).has_value())
      << "counted on to brake from the next step at the earliest, as the follower can";
  const std::optional<double> braked = SafetyBrake(sound, 1.5, Params());
  ASSERT_TRUE(braked.has_value());
  // A step at 25 m/s drives 7.5 m before the follower can answer a brake at
  // the limit: 10 m leave room for a quarter of a m/s^2 more, no more.
  EXPECT_GT(*braked, 0.0);
  EXPECT_LT(*braked, 0.3);
  // Under either reading a follower 2 m/s faster is held back.
  EXPECT_TRUE(SafetyBrake(View(10.0, 27.0, 25.0, PredecessorLowestInputs(old, 20, 0.0, kUMin, false)), 1.5, Params())
                  .has_value());
}

// The sound reading's guarantee: a follower that starts with room to brake
// and applies the safety brake's input at every step (whatever its plan
// wants) never comes within the margin of a predecessor that keeps its
// promises, however it drives within them and beyond them. Random
// predecessors, plans and starts from a seeded stream.
TEST(SafetyBrake, TheSoundReadingKeepsTheMarginAgainstAnyPredecessorThatKeepsItsPromises) {
  Rng rng(7, 0);
  int runs = 0, braked_steps = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Car ahead{rng.Uniform(5.0, 40.0), rng.Uniform(5.0, 35.0)};
    Car own{0.0, rng.Uniform(5.0, 35.0)};
    double accel_seen = 0.0;
    Message newest = Promise(-1, std::vector<double>(5, 0.0), 0.0);
    bool started = false;
    for (int k = 0; k < 60; ++k) {
      // Every few steps a new message arrives, two steps old: a plan within
      // the input bounds and a random box around it.
      if (k % 3 == 0 && k >= 2) {
        std::vector<double> plan;
        for (int l = 0; l < 5; ++l) plan.push_back(rng.Uniform(kUMin, kUMax));
        newest = Promise(k - 2, plan, rng.Uniform(0.0, 2.0));
      }
      const std::vector<double> outlook = PredecessorLowestInputs(newest, k, accel_seen, kUMin, true);
      const SafetyView view = View(ahead.position - own.position, own.speed, ahead.speed, outlook);
      if (!started) {
        if (SmallestGapAhead(view, kUMin, Params()) < kSafetyMarginM) break;  // no room to start from
        started = true;
        ++runs;
      }
      const double planned = rng.Uniform(kUMin, kUMax);
      const std::optional<double> braked = SafetyBrake(view, planned, Params());
      if (braked) ++braked_steps;
      // The predecessor keeps the box it promised for k, and anything within
      // the bounds where nothing was promised.
      double low = kUMin, high = kUMax;
      const int l = k - newest.sent_step;
      if (l >= 0 && l < 5) {
        low = std::max(kUMin, newest.plan[l] - newest.box[l]);
        high = std::min(kUMax, newest.plan[l] + newest.box[l]);
      }
      const double applied = rng.Bernoulli(0.3) ? low : rng.Uniform(low, high);
      ahead.Step(applied);
      accel_seen = applied;
      own.Step(braked.value_or(planned));
      ASSERT_GE(ahead.position - own.position, kSafetyMarginM - 0.02) << "trial " << trial << ", step " << k;
    }
  }
  EXPECT_GT(runs, 100) << "enough starts had room to brake";
  EXPECT_GT(braked_steps, 500) << "and the brake was needed often";
}

}  // namespace
}  // namespace tandem::control
