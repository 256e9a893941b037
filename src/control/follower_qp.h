#pragma once

#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "control/dmpc.h"
#include "control/qp/qp_problem.h"

// The follower's two QPs (docs/method.md 2.4 and 2.5), built from its
// prediction model. Internal to the control realm: SolveFollower uses it,
// and so do the tests of the QP's structure.
namespace tandem::control {

// Position response at k + l to an input applied `steps_after` steps
// earlier: the ballistic B of docs/method.md 2.1 (speed response: T).
inline double PositionGain(double t, int steps_after) { return t * t * (steps_after - 0.5); }

// The nominal relative error e_l = c_l - g_l . v of a follower
// (docs/method.md 2.1, in shifted coordinates), l = 0..H, for position and speed.
struct NominalError {
  std::vector<double> c_position, c_speed;
  std::vector<std::vector<double>> g_position, g_speed;  // [l][m]
};

// What the follower predicts from the message it uses (docs/method.md 2.3).
struct FollowerModel {
  int s{};  // the message's sending step
  std::vector<Uncertainty> uncertainty;
  std::vector<std::pair<int, int>> pattern;  // (m, t) of the K entries allowed
  NominalError nominal;
  std::vector<double> incoming_width;  // b_delta at k + l, l = 0..H-1
};

FollowerModel BuildFollowerModel(const DmpcParams& params, const FollowerInputs& inputs);

// The planned speed stays within [0, max_speed_mps] over the horizon
// (docs/method.md 2.9, Tandem's extension: a vehicle in SUMO cannot
// reverse, and a leader keeps its lane's speed limit):
// 0 <= speed + T sum_{a<l} (x_a + offset_a) <= max for l = 1..H, where
// input a is column inputs[a] plus offset[a]. A bound that the columns'
// bounds cannot violate is not built, so a QP away from standstill and
// from the limit is unchanged.
void AddSpeedBounds(QpProblem& prob, double speed_mps, double step_s, const std::vector<int>& inputs,
                    const std::vector<double>& offsets, double max_speed_mps = std::numeric_limits<double>::infinity());

// Stage 1 minimises J1 over (v, K); stage 2 fixes v and minimises J2 over
// (K, b_Delta) (docs/method.md 2.5).
enum class FollowerStage { kOne, kTwo };
// The fallback softens the relative-state box with a penalised slack
// (docs/method.md 2.5a); input bounds and nesting stay hard.
enum class StateBox { kHard, kSoft };

struct FollowerQpSpec {
  FollowerStage stage{FollowerStage::kOne};
  StateBox state_box{StateBox::kHard};
  std::vector<double> fixed_plan;  // stage 2: v from stage 1
};

struct FollowerQp {
  QpProblem problem;
  std::vector<int> v;                    // columns of v_m
  std::vector<int> box;                  // columns of b_Delta,m
  std::vector<int> slacks;               // state-box slack columns (soft only)
  std::map<std::pair<int, int>, int> k;  // (m, t) -> column of K
};

FollowerQp BuildFollowerQp(const DmpcParams& params, const FollowerInputs& inputs, const FollowerModel& model,
                           const FollowerQpSpec& spec);

}  // namespace tandem::control
