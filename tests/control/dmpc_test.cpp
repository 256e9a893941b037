#include "control/dmpc.h"
#include "control/follower_qp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "control/robust_check.h"
#include "core/rng.h"

namespace tandem::control {
namespace {

FollowerInputs RandomFollower(Rng& rng, const DmpcParams& p) {
  FollowerInputs in;
  in.k = 20;
  const int age = static_cast<int>(rng.Uniform() * 5);  // 0..4
  in.predecessor.sent_step = in.k - age;
  in.predecessor.speed_mps = 25.0 + rng.Uniform(-1.0, 1.0);
  const double gap_error = rng.Uniform(-3.0, 3.0);
  in.position_m = 500.0;
  in.speed_mps = in.predecessor.speed_mps + rng.Uniform(-1.0, 1.0);
  // Place the predecessor's message so that the gap error now is about gap_error.
  in.predecessor.position_m = in.position_m + 5.0 + p.desired_gap_m + p.time_headway_s * in.speed_mps + gap_error -
                              in.predecessor.speed_mps * age * p.step_length_s;
  for (int m = 0; m < p.horizon_steps; ++m) {
    const double nominal = m == 0 ? rng.Uniform(-1.0, 1.0) : rng.Uniform(-2.0, 2.0);
    in.predecessor.plan.push_back(nominal);
    in.predecessor.box.push_back(m == 0 ? 0.0 : rng.Uniform(0.0, 4.0 - std::abs(nominal)) * 0.5);
  }
  in.ages.push_back(age);
  for (int m = 1; m < p.horizon_steps; ++m) in.ages.push_back(static_cast<int>(rng.Uniform() * (age + m + 1)));
  in.has_follower = rng.Uniform() < 0.7;
  in.tau_out_steps = static_cast<int>(rng.Uniform() * 3);
  return in;
}

// Robust constraints hold for every vertex of the uncertainty box and for
// random samples inside it, on randomised follower problems.
void ExpectRobustAtEveryVertexAndInside(const DmpcParams& p) {
  const auto solver = MakeQpSolver(QpBackend::kClp);
  Rng rng = MakeRng(31, RngStream::kTest);
  int solved = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const FollowerInputs in = RandomFollower(rng, p);
    const DmpcDecision d = SolveFollower(p, in, *solver);
    if (d.stage1 != StageStatus::kSolved) continue;
    ++solved;
    const auto u = PredecessorUncertainty(p, in.predecessor, in.k);
    ASSERT_LE(u.size(), 12u);
    for (std::uint32_t vertex = 0; vertex < (1u << u.size()); ++vertex) {
      std::vector<double> du;
      for (std::size_t i = 0; i < u.size(); ++i)
        du.push_back(((vertex >> i) & 1u) ? u[i].half_width_mps2 : -u[i].half_width_mps2);
      ASSERT_LE(WorstExcess(p, in, d, u, du), 1e-6) << "trial " << trial << ", vertex " << vertex;
    }
    for (int sample = 0; sample < 100; ++sample) {
      std::vector<double> du;
      for (const auto& x : u) du.push_back(rng.Uniform(-x.half_width_mps2, x.half_width_mps2));
      ASSERT_LE(WorstExcess(p, in, d, u, du), 1e-6) << "trial " << trial << ", sample " << sample;
    }
  }
  EXPECT_GE(solved, 30) << "most random problems are feasible";
}

TEST(Dmpc, RobustConstraintsHoldAtEveryVertexAndInside) { ExpectRobustAtEveryVertexAndInside(DmpcParams{}); }

// The check above can fail: a plan that ignores the predecessor's deviation
// (no feedback) breaks the box at some vertex of a wide uncertainty.
TEST(Dmpc, TheVertexCheckCatchesAPlanWithoutFeedback) {
  const DmpcParams p;
  FollowerInputs in;
  in.k = 10;
  in.position_m = 100.0;
  in.speed_mps = 25.0;
  in.predecessor = Message{9, 115.0 - 0.3 * 25.0, 25.0, {0, 0, 0, 0, 0}, {0, 1.5, 1.5, 1.5, 1.5}, std::nullopt};
  in.ages = {1, 1, 1, 1, 1};
  DmpcParams tight = p;
  tight.box_position_m = 2.0;
  tight.box_speed_mps = 2.0;
  DmpcDecision d = SolveFollower(tight, in, *MakeQpSolver(QpBackend::kClp));
  ASSERT_EQ(d.stage1, StageStatus::kSolved);
  const auto u = PredecessorUncertainty(tight, in.predecessor, in.k);
  std::vector<double> worst;
  for (const auto& x : u) worst.push_back(x.half_width_mps2);
  EXPECT_LE(WorstExcess(tight, in, d, u, worst), 1e-6);
  d.feedback.clear();
  EXPECT_GT(WorstExcess(tight, in, d, u, worst), 0.1);
}

// The robust check at every vertex, with the time-headway extension (docs/method.md 2.4a): the
// follower's own speed now moves its position error.
TEST(Dmpc, RobustConstraintsHoldWithATimeHeadway) {
  DmpcParams p;
  p.time_headway_s = 1.0;
  ExpectRobustAtEveryVertexAndInside(p);
}

// The held plan of docs/method.md 2.6a moves the nominal beyond a message's
// horizon, not what the box covers: the robust rows still hold at every
// vertex, and every input the predecessor may apply there lies in the box.
TEST(Dmpc, RobustConstraintsHoldWhenTheLastPlannedInputIsHeld) {
  DmpcParams p;
  p.hold_beyond_horizon = true;
  ExpectRobustAtEveryVertexAndInside(p);
  const Message message{10, 0.0, 25.0, {0.5, 1.0, 1.5, 1.5, 1.5}, {0, 0, 0.5, 1, 1}, std::nullopt};
  for (int step = 15; step < 25; ++step) {
    const PlannedEntry beyond = BeyondHorizon(p, message, step);
    EXPECT_DOUBLE_EQ(beyond.input_mps2, step < 20 ? 1.5 : 0.0) << "held for one horizon, then 0; step " << step;
    EXPECT_LE(beyond.input_mps2 - beyond.half_width_mps2, p.input_min_mps2) << step;
    EXPECT_GE(beyond.input_mps2 + beyond.half_width_mps2, p.input_max_mps2) << step;
  }
  p.hold_beyond_horizon = false;
  EXPECT_EQ(BeyondHorizon(p, message, 15).input_mps2, 0.0);
  EXPECT_EQ(BeyondHorizon(p, message, 15).half_width_mps2, p.full_range_mps2()) << "the paper's box, to the bit";
}

// A predecessor that applied its plan exactly: rebased on the measurement
// of its state (docs/method.md 2.3a), the message predicts the same
// relative errors, and only the inputs from k on stay uncertain.
TEST(Dmpc, AMeasuredPredecessorPredictsWhatItsMessageDid) {
  const DmpcParams p;
  FollowerInputs in;
  in.k = 13;
  in.position_m = 100.0;
  in.speed_mps = 24.0;
  in.predecessor = Message{10, 118.0, 25.0, {0.5, -1.0, 1.5, 0.25, -0.5}, {0, 1, 1, 1, 1}, std::nullopt};
  in.ages = {3, 3, 3, 3, 3};
  const double t = p.step_length_s;
  MeasuredPredecessor measured{in.predecessor.position_m, in.predecessor.speed_mps, 0.0};
  for (int step = 10; step < in.k; ++step) {
    measured.accel_mps2 = in.predecessor.plan[static_cast<std::size_t>(step - 10)];
    measured.position_m += measured.speed_mps * t + 0.5 * measured.accel_mps2 * t * t;
    measured.speed_mps += measured.accel_mps2 * t;
  }
  FollowerInputs rebased = in;
  rebased.predecessor = RebasedOnMeasurement(p, in.predecessor, in.k, measured, rebased.ages);
  EXPECT_EQ(rebased.predecessor.sent_step, in.k - 1);
  EXPECT_EQ(rebased.ages.front(), 1);
  const FollowerModel original_model = BuildFollowerModel(p, in);
  const FollowerModel rebased_model = BuildFollowerModel(p, rebased);
  for (int l = 0; l <= p.horizon_steps; ++l) {
    const auto i = static_cast<std::size_t>(l);
    EXPECT_NEAR(rebased_model.nominal.c_position[i], original_model.nominal.c_position[i], 1e-9) << "l " << l;
    EXPECT_NEAR(rebased_model.nominal.c_speed[i], original_model.nominal.c_speed[i], 1e-9) << "l " << l;
  }
  ASSERT_FALSE(rebased_model.uncertainty.empty());
  EXPECT_EQ(rebased_model.uncertainty.front().step, in.k);
  EXPECT_EQ(original_model.uncertainty.front().step, 11);
  for (std::size_t l = 0; l < original_model.incoming_width.size(); ++l) {
    EXPECT_EQ(rebased_model.incoming_width[l], original_model.incoming_width[l]) << "l " << l;
  }
}

// A message older than its own horizon, rebased under the held plan
// (docs/method.md 2.3a, 2.6a): from k on the rebased message reads what the
// message reads, its last planned input held one horizon after its end and
// 0 after that, not the measured acceleration held from k on. (Before this
// was kept, a platoon on corridor_small.yaml braked at its limit behind a
// leader braking at -1: each follower held the braking it saw.)
TEST(Dmpc, AStaleMessageRebasedOnTheRadarStillEndsItsHeldPlan) {
  DmpcParams p;
  p.hold_beyond_horizon = true;
  const Message stale{10, 118.0, 25.0, {0.5, -1.0, 1.5, 0.25, -0.5}, {0, 1, 1, 1, 1}, std::nullopt};
  for (const int k : {17, 19, 23}) {  // 2, 4 and 8 steps beyond its plan (which ends at 15)
    std::vector<int> ages(static_cast<std::size_t>(p.horizon_steps), k - stale.sent_step);
    const MeasuredPredecessor measured{150.0, 24.0, -4.0};
    const Message rebased = RebasedOnMeasurement(p, stale, k, measured, ages);
    EXPECT_EQ(rebased.plan.front(), -4.0) << "the input of k - 1, measured";
    for (int step = k; step < k + p.horizon_steps; ++step) {
      const PlannedEntry want = BeyondHorizon(p, stale, step);
      const auto got = EntryAt(rebased, step);
      ASSERT_TRUE(got.has_value()) << "k " << k << " step " << step;
      EXPECT_EQ(got->input_mps2, step < 20 ? -0.5 : 0.0) << "k " << k << " step " << step;
      EXPECT_EQ(got->input_mps2, want.input_mps2) << "k " << k << " step " << step;
      EXPECT_EQ(got->half_width_mps2, want.half_width_mps2) << "k " << k << " step " << step;
    }
  }
}

// K has exactly the pattern that the delay trajectory allows (docs/method.md 2.4):
// u_{k+m} may react to du_t only for t <= k + m - d_{k+m}.
TEST(Dmpc, FeedbackFollowsThePredictedAges) {
  DmpcParams p;
  const std::vector<int> ages = {2, 2, 3, 4, 4};
  const auto pattern = FeedbackPattern(p, 10, 8, ages);
  const std::set<std::pair<int, int>> expected = {{1, 9}, {2, 9}, {3, 9}, {4, 9}, {4, 10}};
  const std::set<std::pair<int, int>> got(pattern.begin(), pattern.end());
  EXPECT_EQ(got, expected);
  // Smaller predicted ages give more columns: more feedback.
  EXPECT_GT(FeedbackPattern(p, 10, 8, {2, 1, 1, 1, 1}).size(), pattern.size());

  FollowerInputs in;
  in.k = 10;
  in.position_m = 100.0;
  in.speed_mps = 25.0;
  in.predecessor = Message{8, 115.0 - 2 * 0.3 * 25.0, 25.0, {0, 1, 1, 1, 1}, {0, 0.5, 0.5, 0.5, 0.5}, std::nullopt};
  in.ages = ages;
  in.has_follower = true;
  const DmpcDecision d = SolveFollower(p, in, *MakeQpSolver(QpBackend::kClp));
  std::set<std::pair<int, int>> used;
  for (const auto& g : d.feedback) used.insert({g.m, g.step});
  EXPECT_EQ(used, expected);
}

TEST(Dmpc, StageTwoLeavesTheNominalPlanUnchanged) {
  const DmpcParams p;
  const auto solver = MakeQpSolver(QpBackend::kClp);
  Rng rng = MakeRng(8, RngStream::kTest);
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    FollowerInputs in = RandomFollower(rng, p);
    in.has_follower = true;
    const DmpcDecision d = SolveFollower(p, in, *solver);
    if (d.stage2 != StageStatus::kSolved) continue;
    ++checked;
    ASSERT_EQ(d.stage2_plan.size(), d.plan.size());
    for (std::size_t m = 0; m < d.plan.size(); ++m) EXPECT_NEAR(d.stage2_plan[m], d.plan[m], 1e-9);
  }
  EXPECT_GE(checked, 10);
}

TEST(Dmpc, ClpAndIpoptAgreeOnFollowerProblems) {
  const DmpcParams p;
  const auto clp = MakeQpSolver(QpBackend::kClp);
  const auto ipopt = MakeQpSolver(QpBackend::kIpopt);
  Rng rng = MakeRng(12, RngStream::kTest);
  int compared = 0;
  for (int trial = 0; trial < 15; ++trial) {
    const FollowerInputs in = RandomFollower(rng, p);
    const DmpcDecision a = SolveFollower(p, in, *clp);
    const DmpcDecision b = SolveFollower(p, in, *ipopt);
    if (a.stage1 != StageStatus::kSolved || b.stage1 != StageStatus::kSolved) continue;
    ++compared;
    // J1 is strictly convex in v (input weight > 0): v is unique.
    for (std::size_t m = 0; m < a.plan.size(); ++m) EXPECT_NEAR(a.plan[m], b.plan[m], 1e-4) << "trial " << trial;
  }
  EXPECT_GE(compared, 8);
}

TEST(Dmpc, LeaderTightensWhileItsFollowerCannotHearIt) {
  DmpcParams p;
  LeaderInputs in;
  in.k = 9;
  in.position_m = in.reference_position_m = 300.0;
  in.speed_mps = in.reference_speed_mps = 25.0;
  in.reference_inputs = {0, 0, 0, 0, 0};
  in.has_follower = true;
  in.tau_out_steps = 2;
  const DmpcDecision predicted = SolveLeader(p, in, *MakeQpSolver(QpBackend::kClp));
  EXPECT_EQ(predicted.box, (std::vector<double>{0.0, 0.0, 0.0, 1.5, 1.5}));
  in.run_stage2 = false;  // worst-case: b_lead wherever nesting allows
  const DmpcDecision worst = SolveLeader(p, in, *MakeQpSolver(QpBackend::kClp));
  EXPECT_EQ(worst.box, (std::vector<double>{0.0, 1.5, 1.5, 1.5, 1.5}));
  EXPECT_EQ(worst.stage2, StageStatus::kSkipped);
}

// docs/method.md 2.9: a leader at 1 m/s whose reference brakes hard, 1 m
// behind its reference position, plans no speed below 0, and one at 13 m/s
// below a 12 m/s limit plans none above it; far from both, no row is built.
TEST(Dmpc, LeaderPlansItsSpeedWithinZeroAndTheLimit) {
  DmpcParams p;
  const double t = p.step_length_s;
  for (const auto& backend : {QpBackend::kDense, QpBackend::kClp}) {
    LeaderInputs in;
    in.k = 9;
    in.position_m = 100.0;
    in.reference_position_m = 99.0;
    in.speed_mps = 1.0;
    in.reference_speed_mps = 0.0;
    in.reference_inputs = {-4, -4, -4, -4, -4};
    const DmpcDecision stopping = SolveLeader(p, in, *MakeQpSolver(backend));
    double v = in.speed_mps;
    for (double u : stopping.plan) {
      v += t * u;
      EXPECT_GE(v, -1e-7);
    }
    in.speed_mps = 11.0;
    in.reference_speed_mps = 14.0;
    in.position_m = 100.0;
    in.reference_position_m = 110.0;
    in.reference_inputs = {4, 4, 4, 4, 4};
    in.max_speed_mps = 12.0;
    const DmpcDecision limited = SolveLeader(p, in, *MakeQpSolver(backend));
    v = in.speed_mps;
    for (double u : limited.plan) {
      v += t * u;
      EXPECT_LE(v, 12.0 + 1e-7);
    }
    EXPECT_GT(v, 11.9) << "it still drives at the limit";
  }
  QpProblem far;
  std::vector<int> columns;
  for (int m = 0; m < 5; ++m) columns.push_back(far.AddVariable(0.0, -4.0, 4.0));
  AddSpeedBounds(far, 25.0, t, columns, std::vector<double>(5, 0.0), 33.0);
  EXPECT_EQ(far.rows(), 0) << "25 m/s cannot reach 0 or 33 m/s in 5 steps of at most 4 m/s^2";
  AddSpeedBounds(far, 2.0, t, columns, std::vector<double>(5, 0.0));
  EXPECT_EQ(far.rows(), 4) << "from 2 m/s, the speed after steps 2 to 5 could be below 0";
}

}  // namespace
}  // namespace tandem::control

namespace tandem::control {
namespace {

// Infeasibility never crashes (docs/method.md 2.5a): a follower that starts
// outside the relative-state box gets the soft re-solve, which keeps the
// input bounds hard and reports the size of the violation.
TEST(Dmpc, AnInfeasibleStartFallsBackToTheSoftReSolve) {
  const DmpcParams p;
  FollowerInputs in;
  in.k = 10;
  in.position_m = 100.0 - 25.0;  // 25 m further back than desired: outside the 10 m box
  in.speed_mps = 25.0;
  in.predecessor = Message{9, 115.0 - 0.3 * 25.0, 25.0, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, std::nullopt};
  in.ages = {1, 1, 1, 1, 1};
  const DmpcDecision d = SolveFollower(p, in, *MakeQpSolver(QpBackend::kClp));
  EXPECT_EQ(d.stage1, StageStatus::kFallbackSoft);
  EXPECT_GT(d.max_box_slack, 1.0);
  for (double v : d.plan) {
    EXPECT_GE(v, p.input_min_mps2 - 1e-9);
    EXPECT_LE(v, p.input_max_mps2 + 1e-9);
  }
  EXPECT_GT(d.input_mps2, 1.0) << "it closes the gap as hard as it may";
}

}  // namespace
}  // namespace tandem::control
