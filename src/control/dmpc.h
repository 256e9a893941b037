#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "control/qp/qp_solver.h"
#include "core/message.h"

// The delay-aware two-stage robust distributed MPC of docs/method.md 2, as pure
// functions of plain data: no SUMO and no network types. Coordinates are
// route positions (front bumpers) and speeds; inputs are accelerations.
namespace tandem::control {

struct DmpcParams {
  double step_length_s{0.3};
  int horizon_steps{5};
  double input_min_mps2{-4.0};
  double input_max_mps2{4.0};
  double box_position_m{10.0};  // |relative position error| bound (docs/method.md 2.1)
  double box_speed_mps{10.0};
  double weight_position{1.0};
  double weight_speed{1.0};
  double weight_input{0.1};
  double terminal_scale{1.0};
  double desired_gap_m{10.0};
  // The follower's gap grows with its own speed, desired_gap_m + h v (an
  // extension, docs/method.md 2.4a); 0 is the paper's constant gap.
  double time_headway_s{0.0};
  double leader_box_mps2{1.5};      // b_lead
  double slack_penalty{1e4};        // fallback's quadratic penalty on box slack (docs/method.md 2.5a)
  bool disturbance_feedback{true};  // false: K = 0, an ablation
  // Beyond the horizon of the message a follower plans with, its
  // predecessor's nominal input is the message's last planned one (an
  // extension, docs/method.md 2.6a); false: 0, the paper's reading.
  bool hold_beyond_horizon{false};
  double full_range_mps2() const { return std::max(-input_min_mps2, input_max_mps2); }
};

// The message a vehicle sends (docs/method.md 2.2), shared with the network
// that carries it.
using Message = tandem::Message;

// A vehicle's own last promise, to nest the next one in (docs/method.md 2.2).
using Promise = Message;

enum class StageStatus { kSolved, kFallbackSoft, kFallbackPreviousPlan, kSkipped };
std::string StageStatusName(StageStatus status);

struct DmpcDecision {
  double input_mps2{};       // applied now: plan[0]
  std::vector<double> plan;  // v, k..k+H-1
  std::vector<double> box;   // b_Delta promised, k..k+H-1
  StageStatus stage1{StageStatus::kSolved};
  StageStatus stage2{StageStatus::kSkipped};
  double stage1_ms{};
  double stage2_ms{};
  double max_box_slack{};  // size of the fallback's relative-state violation, 0 when none
  // Why stage 1 fell back (the status of the solve that failed: the hard
  // problem's before the soft re-solve, the soft one's before the previous
  // plan); nothing when it did not.
  std::optional<QpStatus> fallback_cause;
  // The disturbance feedback u_{k+m} = v_m + sum K_{m,t} du_t of the final
  // stage, as (m, t, K_{m,t}); empty for a leader.
  struct Gain {
    int m{};
    int step{};
    double value{};
  };
  std::vector<Gain> feedback;
  std::vector<double> stage2_plan;  // v as stage 2 returned it (fixed: equal to plan)
};

// What every vehicle's DMPC knows of itself at step k, and how its method
// has it promise.
struct OwnInputs {
  int k{};
  double position_m{};
  double speed_mps{};
  std::optional<Promise> own_previous;  // nesting applies when set
  bool has_follower{false};             // stage 2 and nesting only then
  bool nest_promises{true};             // false: zero-delay, whose follower never holds an old promise
  int tau_out_steps{0};                 // predicted delay of its own message
  bool run_stage2{true};                // false: worst-case and latest, largest boxes instead
};

// What a follower knows at step k (docs/method.md 2.3, 2.4).
struct FollowerInputs : OwnInputs {
  Message predecessor;  // the message it uses, sent at s = k - d_k
  double predecessor_length_m{5.0};
  // Information age at k + l, l = 0..H-1, that the policy may count on: the
  // sparsity of K follows it. ages[0] = k - predecessor.sent_step.
  std::vector<int> ages;
};

DmpcDecision SolveFollower(const DmpcParams& params, const FollowerInputs& inputs, const QpSolver& solver);

// The extension of docs/method.md 2.3a: a follower that measures its
// predecessor's position and speed at k, and the acceleration it applied
// over the last step, plans with the message `used` rebased on that
// measurement. The result is sent at k - 1, from the state the measurement
// implies, with the input of k - 1 known exactly and `used`'s nominal
// inputs and boxes from k to the end of the follower's horizon (beyond
// `used`'s own horizon as BeyondHorizon reads it). The estimate (10) from
// the older state, and the uncertainty of the inputs before k, drop out. A
// message of k itself is returned as it is. `ages` (FollowerInputs::ages)
// gets the rebased message's age, 1, at its head.
struct MeasuredPredecessor {
  double position_m{};
  double speed_mps{};
  double accel_mps2{};
};
Message RebasedOnMeasurement(const DmpcParams& params, const Message& used, int k, const MeasuredPredecessor& measured,
                             std::vector<int>& ages);

struct LeaderInputs : OwnInputs {
  // The reference state at k and the reference inputs the leader knows at
  // k for k..k+H-1 (docs/method.md 2.7). Without stage 2 it promises b_lead
  // wherever nesting allows.
  double reference_position_m{};
  double reference_speed_mps{};
  std::vector<double> reference_inputs;
  // The lowest lane speed limit within reach of its horizon (docs/method.md
  // 2.8, 2.9): its planned speed stays below it. Infinite without one.
  double max_speed_mps{std::numeric_limits<double>::infinity()};
};

DmpcDecision SolveLeader(const DmpcParams& params, const LeaderInputs& inputs, const QpSolver& solver);

// What a follower assumes of its predecessor's input at `step`, beyond the
// horizon of `message`: the nominal (0; with params.hold_beyond_horizon its
// last planned input, for one more horizon) and a half-width that covers the
// whole input range around it, so that the robust rows stay sound
// (docs/method.md 2.3, 2.6a).
PlannedEntry BeyondHorizon(const DmpcParams& params, const Message& message, int step);

// What a follower assumes of its predecessor's input at `step` by `message`:
// the planned entry where the message covers `step`, else BeyondHorizon.
PlannedEntry PredecessorInputAt(const DmpcParams& params, const Message& message, int step);

// The follower's uncertainty: the predecessor's inputs t = s+1 .. k+H-1,
// with the half-width it may deviate by (message box, or the full input
// range beyond the message's horizon). Exposed for tests.
struct Uncertainty {
  int step{};
  double nominal_mps2{};
  double half_width_mps2{};
};
std::vector<Uncertainty> PredecessorUncertainty(const DmpcParams& params, const Message& message, int k);

// The K entries the policy may use: (m, t) with s+1 <= t <= k+m - ages[m]
// (docs/method.md 2.4). Exposed for tests.
std::vector<std::pair<int, int>> FeedbackPattern(const DmpcParams& params, int k, int sent_step,
                                                 const std::vector<int>& ages);

}  // namespace tandem::control
