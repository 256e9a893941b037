#include "control/dmpc.h"

#include "control/follower_qp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

namespace tandem::control {
namespace {

double Milliseconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The largest box around each planned input that the previous promise and
// the input bounds allow (worst-case, docs/method.md 2.5).
std::vector<double> LargestBoxes(const DmpcParams& p, int k, const std::vector<double>& plan,
                                 const std::optional<Promise>& previous, bool nested, double cap) {
  std::vector<double> boxes(plan.size(), 0.0);
  for (std::size_t m = 1; m < plan.size(); ++m) {
    double lo = p.input_min_mps2;
    double hi = p.input_max_mps2;
    if (nested && previous) {
      if (const auto entry = EntryAt(*previous, k + static_cast<int>(m))) {
        lo = std::max(lo, entry->input_mps2 - entry->half_width_mps2);
        hi = std::min(hi, entry->input_mps2 + entry->half_width_mps2);
      }
    }
    boxes[m] = std::clamp(std::min(plan[m] - lo, hi - plan[m]), 0.0, cap);
  }
  return boxes;
}

// The fallback of last resort: the previous plan, shifted, which lies in the
// boxes already promised (docs/method.md 2.5a: never apply an unsolved plan).
DmpcDecision PreviousPlan(const DmpcParams& p, int k, const std::optional<Promise>& previous) {
  DmpcDecision d;
  const auto h = static_cast<std::size_t>(p.horizon_steps);
  d.plan.assign(h, 0.0);
  d.box.assign(h, 0.0);
  if (previous) {
    for (std::size_t m = 0; m < h; ++m) {
      if (const auto entry = EntryAt(*previous, k + static_cast<int>(m))) {
        d.plan[m] = entry->input_mps2;
        d.box[m] = m == 0 ? 0.0 : entry->half_width_mps2;
      }
    }
  }
  d.input_mps2 = d.plan[0];
  d.stage1 = StageStatus::kFallbackPreviousPlan;
  return d;
}

}  // namespace

std::string StageStatusName(StageStatus status) {
  switch (status) {
    case StageStatus::kSolved: return "solved";
    case StageStatus::kFallbackSoft: return "fallback_soft";
    case StageStatus::kFallbackPreviousPlan: return "fallback_previous_plan";
    case StageStatus::kSkipped: return "skipped";
  }
  return "skipped";
}

PlannedEntry BeyondHorizon(const DmpcParams& params, const Message& message, int step) {
  const int plan_end = message.sent_step + static_cast<int>(message.plan.size());  // the first step it does not plan
  const bool held = params.hold_beyond_horizon && !message.plan.empty() && step < plan_end + params.horizon_steps;
  const double nominal = held ? message.plan.back() : 0.0;
  // At a nominal of 0 this is full_range_mps2(), the paper's box.
  return {nominal, std::max(params.input_max_mps2 - nominal, nominal - params.input_min_mps2)};
}

PlannedEntry PredecessorInputAt(const DmpcParams& params, const Message& message, int step) {
  if (const auto entry = EntryAt(message, step)) return *entry;
  return BeyondHorizon(params, message, step);
}

std::vector<Uncertainty> PredecessorUncertainty(const DmpcParams& params, const Message& message, int k) {
  std::vector<Uncertainty> list;
  for (int step = message.sent_step + 1; step <= k + params.horizon_steps - 1; ++step) {
    const PlannedEntry entry = PredecessorInputAt(params, message, step);
    list.push_back({step, entry.input_mps2, entry.half_width_mps2});
  }
  return list;
}

Message RebasedOnMeasurement(const DmpcParams& params, const Message& used, int k, const MeasuredPredecessor& measured,
                             std::vector<int>& ages) {
  if (used.sent_step >= k) return used;
  const double t = params.step_length_s;
  Message rebased;
  rebased.sent_step = k - 1;
  rebased.speed_mps = measured.speed_mps - measured.accel_mps2 * t;
  rebased.position_m = measured.position_m - rebased.speed_mps * t - 0.5 * measured.accel_mps2 * t * t;
  rebased.plan.push_back(measured.accel_mps2);
  rebased.box.push_back(0.0);
  // Every step of the follower's horizon is written out as `used` reads
  // there, beyond its horizon too: left to the rebased message, the reading
  // beyond the horizon (2.6a's held plan) would start from k and hold the
  // measured acceleration, one horizon after every step, without end.
  for (int step = k; step < k + params.horizon_steps; ++step) {
    const PlannedEntry entry = PredecessorInputAt(params, used, step);
    rebased.plan.push_back(entry.input_mps2);
    rebased.box.push_back(entry.half_width_mps2);
  }
  if (!ages.empty()) ages.front() = 1;
  return rebased;
}

std::vector<std::pair<int, int>> FeedbackPattern(const DmpcParams& params, int k, int sent_step,
                                                 const std::vector<int>& ages) {
  std::vector<std::pair<int, int>> pattern;
  for (int m = 0; m < params.horizon_steps; ++m) {
    const int age = m < static_cast<int>(ages.size()) ? ages[static_cast<std::size_t>(m)]
                                                      : ages.back() + (m - static_cast<int>(ages.size()) + 1);
    const int newest_known = k + m - age;
    for (int step = sent_step + 1; step <= newest_known && step <= k + params.horizon_steps - 1; ++step) {
      pattern.push_back({m, step});
    }
  }
  return pattern;
}

DmpcDecision SolveFollower(const DmpcParams& params, const FollowerInputs& in, const QpSolver& solver) {
  if (static_cast<int>(in.ages.size()) < 1) throw std::invalid_argument("follower ages: expected at least 1, got 0");
  const FollowerModel model = BuildFollowerModel(params, in);
  const auto h = static_cast<std::size_t>(params.horizon_steps);
  DmpcDecision decision;

  // Stage 1: min J1 over (v, K); on failure the soft re-solve (docs/method.md 2.5a).
  auto start = std::chrono::steady_clock::now();
  FollowerQpSpec spec;
  FollowerQp stage1 = BuildFollowerQp(params, in, model, spec);
  QpResult result = solver.Solve(stage1.problem);
  if (!result.ok()) {
    decision.fallback_cause = result.status;
    spec.state_box = StateBox::kSoft;
    stage1 = BuildFollowerQp(params, in, model, spec);
    result = solver.Solve(stage1.problem);
  }
  decision.stage1_ms = Milliseconds(start);
  if (!result.ok()) {
    DmpcDecision fallback = PreviousPlan(params, in.k, in.own_previous);
    fallback.stage1_ms = decision.stage1_ms;
    fallback.fallback_cause = result.status;
    return fallback;
  }
  decision.stage1 = spec.state_box == StateBox::kSoft ? StageStatus::kFallbackSoft : StageStatus::kSolved;
  for (std::size_t m = 0; m < h; ++m) decision.plan.push_back(result.x[static_cast<std::size_t>(stage1.v[m])]);
  for (std::size_t m = 0; m < h; ++m) decision.box.push_back(result.x[static_cast<std::size_t>(stage1.box[m])]);
  for (int c : stage1.slacks)
    decision.max_box_slack = std::max(decision.max_box_slack, result.x[static_cast<std::size_t>(c)]);
  auto read_feedback = [&decision](const FollowerQp& qp, const QpResult& r) {
    decision.feedback.clear();
    for (const auto& [key, column] : qp.k)
      decision.feedback.push_back({key.first, key.second, r.x[static_cast<std::size_t>(column)]});
  };
  read_feedback(stage1, result);

  if (in.has_follower && in.run_stage2) {
    // Stage 2: v fixed, min J2 over (K, b_Delta) (docs/method.md 2.5).
    start = std::chrono::steady_clock::now();
    spec.stage = FollowerStage::kTwo;
    spec.fixed_plan = decision.plan;
    const FollowerQp stage2 = BuildFollowerQp(params, in, model, spec);
    const QpResult second = solver.Solve(stage2.problem);
    decision.stage2_ms = Milliseconds(start);
    if (second.ok()) {
      decision.stage2 = StageStatus::kSolved;
      for (std::size_t m = 0; m < h; ++m) decision.box[m] = second.x[static_cast<std::size_t>(stage2.box[m])];
      for (std::size_t m = 0; m < h; ++m)
        decision.stage2_plan.push_back(second.x[static_cast<std::size_t>(stage2.v[m])]);
      read_feedback(stage2, second);
    } else {
      decision.stage2 = StageStatus::kFallbackPreviousPlan;  // stage 1's boxes stand: they are feasible
    }
  } else if (in.has_follower) {
    decision.box =
        LargestBoxes(params, in.k, decision.plan, in.own_previous, in.nest_promises, params.full_range_mps2());
  }
  for (double& b : decision.box) b = std::max(0.0, b);
  decision.box[0] = 0.0;
  decision.input_mps2 = decision.plan[0];
  return decision;
}

DmpcDecision SolveLeader(const DmpcParams& params, const LeaderInputs& in, const QpSolver& solver) {
  const int h = params.horizon_steps;
  const double t = params.step_length_s;
  DmpcDecision decision;
  const auto start = std::chrono::steady_clock::now();

  // Stage 1: track the reference. z_m = v_m - u_ref_m; e_l = e0 + ev0 l T + sum g z.
  QpProblem prob;
  std::vector<int> z;
  const bool nested = in.has_follower && in.nest_promises && in.own_previous.has_value();
  for (int m = 0; m < h; ++m) {
    double lo = params.input_min_mps2;
    double hi = params.input_max_mps2;
    if (nested) {
      if (const auto entry = EntryAt(*in.own_previous, in.k + m)) {
        lo = std::max(lo, entry->input_mps2 - entry->half_width_mps2);
        hi = std::min(hi, entry->input_mps2 + entry->half_width_mps2);
      }
    }
    const double ref = in.reference_inputs[static_cast<std::size_t>(m)];
    z.push_back(prob.AddVariable(0.0, lo - ref, hi - ref));
    prob.AddHessian(z.back(), z.back(), 2.0 * params.weight_input);
  }
  AddSpeedBounds(prob, in.speed_mps, t, z, in.reference_inputs, in.max_speed_mps);
  const double e0 = in.position_m - in.reference_position_m;
  const double ev0 = in.speed_mps - in.reference_speed_mps;
  for (int l = 1; l <= h; ++l) {
    const double scale = l == h ? params.terminal_scale : 1.0;
    for (int component = 0; component < 2; ++component) {
      const bool position = component == 0;
      const double weight = scale * (position ? params.weight_position : params.weight_speed);
      const double c = position ? e0 + ev0 * l * t : ev0;
      for (int a = 0; a < l; ++a) {
        const double ga = position ? PositionGain(t, l - a) : t;
        prob.q[static_cast<std::size_t>(z[static_cast<std::size_t>(a)])] += 2.0 * weight * c * ga;
        for (int b = a; b < l; ++b) {
          const double gb = position ? PositionGain(t, l - b) : t;
          prob.AddHessian(z[static_cast<std::size_t>(a)], z[static_cast<std::size_t>(b)], 2.0 * weight * ga * gb);
        }
      }
    }
  }
  const QpResult result = solver.Solve(prob);
  decision.stage1_ms = Milliseconds(start);
  if (!result.ok()) {
    DmpcDecision fallback = PreviousPlan(params, in.k, in.own_previous);
    fallback.stage1_ms = decision.stage1_ms;
    fallback.fallback_cause = result.status;
    return fallback;
  }
  for (int m = 0; m < h; ++m) {
    decision.plan.push_back(result.x[static_cast<std::size_t>(z[static_cast<std::size_t>(m)])] +
                            in.reference_inputs[static_cast<std::size_t>(m)]);
  }
  // Stage 2 in closed form: its objective is separable per box, so each box
  // is its target clipped to what nesting and the input bounds allow:
  // 0 while the follower cannot hear it yet (l <= tau_out), b_lead after.
  const std::vector<double> room =
      LargestBoxes(params, in.k, decision.plan, in.own_previous, nested, params.full_range_mps2());
  decision.box.assign(static_cast<std::size_t>(h), 0.0);
  if (in.has_follower) {
    for (int m = 1; m < h; ++m) {
      const double target = (in.run_stage2 && m <= in.tau_out_steps) ? 0.0 : params.leader_box_mps2;
      decision.box[static_cast<std::size_t>(m)] = std::min(target, room[static_cast<std::size_t>(m)]);
    }
    decision.stage2 = in.run_stage2 ? StageStatus::kSolved : StageStatus::kSkipped;
  }
  decision.input_mps2 = decision.plan[0];
  return decision;
}

}  // namespace tandem::control
