#include "control/dmpc.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

namespace tandem::control {
namespace {

// A tiny cost on |K| keeps stage 1's feedback, which its objective does not
// decide, small and the solution unique.
constexpr double kFeedbackRegularisation = 1e-6;

double Milliseconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The nominal relative error e_l = c_l - g_l . v of a follower (method.md
// 2.1, in shifted coordinates), l = 0..H, for position and speed.
struct NominalError {
  std::vector<double> c_position, c_speed;
  std::vector<std::vector<double>> g_position, g_speed;  // [l][m]
};

// Position and speed response at k + l to an input applied at step `at`
// (both measured from the same origin step): the ballistic B of method.md 2.1.
double PositionGain(double t, int steps_after) { return t * t * (steps_after - 0.5); }

struct FollowerModel {
  int s{};
  std::vector<Uncertainty> uncertainty;
  std::vector<std::pair<int, int>> pattern;  // (m, t)
  NominalError nominal;
  std::vector<double> incoming_width;  // b_delta at k + l, l = 0..H-1
};

FollowerModel BuildModel(const DmpcParams& p, const FollowerInputs& in) {
  const int h = p.horizon_steps;
  const double t = p.step_length_s;
  const Message& msg = in.predecessor;
  FollowerModel model;
  model.s = msg.sent_step;
  model.uncertainty = PredecessorUncertainty(p, msg, in.k);
  model.pattern = FeedbackPattern(p, in.k, msg.sent_step, in.ages);
  auto nominal_input = [&](int step) {
    const int index = step - msg.sent_step;
    return index >= 0 && index < static_cast<int>(msg.plan.size()) ? msg.plan[static_cast<std::size_t>(index)] : 0.0;
  };
  NominalError& e = model.nominal;
  for (int l = 0; l <= h; ++l) {
    const int until = in.k + l;  // predecessor state at k + l
    double pj = msg.position_m + msg.speed_mps * (until - msg.sent_step) * t;
    double vj = msg.speed_mps;
    for (int step = msg.sent_step; step < until; ++step) {
      pj += nominal_input(step) * PositionGain(t, until - step);
      vj += nominal_input(step) * t;
    }
    e.c_position.push_back(pj - in.predecessor_length_m - p.desired_gap_m - (in.position_m + in.speed_mps * l * t));
    e.c_speed.push_back(vj - in.speed_mps);
    std::vector<double> gp(static_cast<std::size_t>(h), 0.0), gv(static_cast<std::size_t>(h), 0.0);
    for (int m = 0; m < l && m < h; ++m) {
      gp[static_cast<std::size_t>(m)] = PositionGain(t, l - m);
      gv[static_cast<std::size_t>(m)] = t;
    }
    e.g_position.push_back(gp);
    e.g_speed.push_back(gv);
  }
  for (int l = 0; l < h; ++l) {
    const int step = in.k + l;
    const int index = step - msg.sent_step;
    double width = 0.0;
    if (index >= 1) width = index < static_cast<int>(msg.box.size()) ? msg.box[static_cast<std::size_t>(index)] : p.full_range_mps2();
    model.incoming_width.push_back(width);
  }
  return model;
}

struct FollowerQp {
  QpProblem problem;
  std::vector<int> v;                    // columns of v_m
  std::vector<int> box;                  // columns of b_Delta,m
  std::vector<int> slacks;               // box slack columns (soft mode)
  std::map<std::pair<int, int>, int> k;  // (m, t) -> column of K
};

// Builds stage 1 (fixed_v empty) or stage 2 (v fixed) of a follower, hard or
// soft (slack on the relative-state box, method.md 2.5a).
FollowerQp BuildFollowerQp(const DmpcParams& p, const FollowerInputs& in, const FollowerModel& model,
                           const std::vector<double>* fixed_v, bool soft) {
  const int h = p.horizon_steps;
  const double t = p.step_length_s;
  FollowerQp qp;
  QpProblem& prob = qp.problem;

  for (int m = 0; m < h; ++m) {
    const double lo = fixed_v ? (*fixed_v)[static_cast<std::size_t>(m)] : p.input_min_mps2;
    const double hi = fixed_v ? (*fixed_v)[static_cast<std::size_t>(m)] : p.input_max_mps2;
    qp.v.push_back(prob.AddVariable(0.0, lo, hi));
  }
  // K and |K| (column a), and the rows a >= K, a >= -K.
  std::map<std::pair<int, int>, int> abs_k;
  for (const auto& [m, step] : model.pattern) {
    const int kc = prob.AddVariable(0.0, -kQpInfinity, kQpInfinity);
    const int ac = prob.AddVariable(fixed_v ? 0.0 : kFeedbackRegularisation, 0.0, kQpInfinity);
    qp.k[{m, step}] = kc;
    abs_k[{m, step}] = ac;
    const int r1 = prob.AddRow(0.0, kQpInfinity);
    prob.AddConstraint(r1, ac, 1.0);
    prob.AddConstraint(r1, kc, -1.0);
    const int r2 = prob.AddRow(0.0, kQpInfinity);
    prob.AddConstraint(r2, ac, 1.0);
    prob.AddConstraint(r2, kc, 1.0);
  }
  auto width_of = [&](int step) {
    for (const Uncertainty& u : model.uncertainty) {
      if (u.step == step) return u.half_width_mps2;
    }
    return 0.0;
  };
  // b_Delta,m >= sum_t |K_{m,t}| b_t: the box it promises bounds its reaction
  // set (method.md 2.4), as the duality slack's Z_u b_delta does. It may be
  // wider than the reaction: stage 2 balances it against the incoming box, so
  // that a follower whose predecessor's inputs are known exactly for a while
  // does not promise a zero box and pin its own future inputs.
  for (int m = 0; m < h; ++m) {
    const int bc = prob.AddVariable(0.0, 0.0, kQpInfinity);
    qp.box.push_back(bc);
    const int row = prob.AddRow(0.0, kQpInfinity);
    prob.AddConstraint(row, bc, 1.0);
    for (const auto& [key, ac] : abs_k) {
      if (key.first == m) prob.AddConstraint(row, ac, -width_of(key.second));
    }
  }
  // Robust input bounds: |v_m| + b_Delta,m within the input bounds.
  for (int m = 0; m < h; ++m) {
    const int up = prob.AddRow(-kQpInfinity, p.input_max_mps2);
    prob.AddConstraint(up, qp.v[static_cast<std::size_t>(m)], 1.0);
    prob.AddConstraint(up, qp.box[static_cast<std::size_t>(m)], 1.0);
    const int down = prob.AddRow(p.input_min_mps2, kQpInfinity);
    prob.AddConstraint(down, qp.v[static_cast<std::size_t>(m)], 1.0);
    prob.AddConstraint(down, qp.box[static_cast<std::size_t>(m)], -1.0);
  }
  // Nesting: the new box for k + m inside the previous promise (method.md 2.2).
  if (in.has_follower && in.own_previous) {
    const Promise& prev = *in.own_previous;
    for (int m = 0; m < h; ++m) {
      const int index = in.k + m - prev.sent_step;
      if (index < 0 || index >= static_cast<int>(prev.plan.size())) continue;
      const double centre = prev.plan[static_cast<std::size_t>(index)];
      const double half = prev.box[static_cast<std::size_t>(index)];
      const int up = prob.AddRow(-kQpInfinity, centre + half);
      prob.AddConstraint(up, qp.v[static_cast<std::size_t>(m)], 1.0);
      prob.AddConstraint(up, qp.box[static_cast<std::size_t>(m)], 1.0);
      const int down = prob.AddRow(centre - half, kQpInfinity);
      prob.AddConstraint(down, qp.v[static_cast<std::size_t>(m)], 1.0);
      prob.AddConstraint(down, qp.box[static_cast<std::size_t>(m)], -1.0);
    }
  }
  // Robust relative-state box, l = 1..H: |e_l(v)| + sum_t |G_{l,t}(K)| b_t <= bound,
  // G the coefficient of delta u_t: the predecessor's response minus the
  // follower's through K (method.md 2.4; the row-wise absolute-value form of
  // the duality slack).
  const NominalError& e = model.nominal;
  for (int l = 1; l <= h; ++l) {
    for (int component = 0; component < 2; ++component) {
      const bool position = component == 0;
      const double bound = position ? p.box_position_m : p.box_speed_mps;
      const double c = position ? e.c_position[static_cast<std::size_t>(l)] : e.c_speed[static_cast<std::size_t>(l)];
      const auto& g = position ? e.g_position[static_cast<std::size_t>(l)] : e.g_speed[static_cast<std::size_t>(l)];
      // Sum of |G| b over the uncertainties, as constants and w columns.
      double constant_spread = 0.0;
      std::vector<std::pair<int, double>> spread;  // (w column, b_t)
      for (const Uncertainty& u : model.uncertainty) {
        if (u.step > in.k + l - 1 || u.half_width_mps2 <= 0.0) continue;
        const double own_pred = position ? PositionGain(t, in.k + l - u.step) : t;
        std::vector<std::pair<int, double>> k_terms;
        for (int m = 0; m < l && m < h; ++m) {
          const auto found = qp.k.find({m, u.step});
          if (found != qp.k.end()) k_terms.push_back({found->second, position ? PositionGain(t, l - m) : t});
        }
        if (k_terms.empty()) {
          constant_spread += std::abs(own_pred) * u.half_width_mps2;
          continue;
        }
        const int w = prob.AddVariable(0.0, 0.0, kQpInfinity);
        // w >= own_pred - sum K coef  and  w >= -(own_pred - sum K coef)
        const int r1 = prob.AddRow(own_pred, kQpInfinity);
        prob.AddConstraint(r1, w, 1.0);
        for (const auto& [kc, coef] : k_terms) prob.AddConstraint(r1, kc, coef);
        const int r2 = prob.AddRow(-own_pred, kQpInfinity);
        prob.AddConstraint(r2, w, 1.0);
        for (const auto& [kc, coef] : k_terms) prob.AddConstraint(r2, kc, -coef);
        spread.push_back({w, u.half_width_mps2});
      }
      int slack = -1;
      if (soft) {
        slack = prob.AddVariable(0.0, 0.0, kQpInfinity);
        prob.AddHessian(slack, slack, 2.0 * p.slack_penalty);
        qp.slacks.push_back(slack);
      }
      // +e side: c - g.v + spread <= bound (+ slack)
      for (const double sign : {1.0, -1.0}) {
        const int row = prob.AddRow(-kQpInfinity, bound - sign * c - constant_spread);
        for (int m = 0; m < h; ++m) {
          if (g[static_cast<std::size_t>(m)] != 0.0) prob.AddConstraint(row, qp.v[static_cast<std::size_t>(m)], -sign * g[static_cast<std::size_t>(m)]);
        }
        for (const auto& [w, width] : spread) prob.AddConstraint(row, w, width);
        if (slack >= 0) prob.AddConstraint(row, slack, -1.0);
      }
    }
  }
  if (!fixed_v) {
    // J1 (paper eq. V1): sum_{l=1..H-1} q (e_l)^2 + Q_T (e_H)^2 + r sum_m v_m^2,
    // with e_l = c_l - g_l . v, so (c - g.v)^2 adds 2 g g' to P and -2 c g to q.
    for (int l = 1; l <= h; ++l) {
      const double scale = l == h ? p.terminal_scale : 1.0;
      for (int component = 0; component < 2; ++component) {
        const bool position = component == 0;
        const double weight = scale * (position ? p.weight_position : p.weight_speed);
        if (weight == 0.0) continue;
        const double c = position ? e.c_position[static_cast<std::size_t>(l)] : e.c_speed[static_cast<std::size_t>(l)];
        const auto& g = position ? e.g_position[static_cast<std::size_t>(l)] : e.g_speed[static_cast<std::size_t>(l)];
        for (int a = 0; a < h; ++a) {
          const double ga = g[static_cast<std::size_t>(a)];
          if (ga == 0.0) continue;
          prob.q[static_cast<std::size_t>(qp.v[static_cast<std::size_t>(a)])] += -2.0 * weight * c * ga;
          for (int b = a; b < h; ++b) {
            const double gb = g[static_cast<std::size_t>(b)];
            if (gb != 0.0) prob.AddHessian(qp.v[static_cast<std::size_t>(a)], qp.v[static_cast<std::size_t>(b)], 2.0 * weight * ga * gb);
          }
        }
      }
    }
    for (int m = 0; m < h; ++m) prob.AddHessian(qp.v[static_cast<std::size_t>(m)], qp.v[static_cast<std::size_t>(m)], 2.0 * p.weight_input);
  } else {
    // J2 (method.md 2.5): sum_{l=1..H-1} (b_delta,l - b_Delta,l)^2 + sum_{l=0..tau_out} b_Delta,l^2.
    for (int l = 0; l < h; ++l) {
      const int bc = qp.box[static_cast<std::size_t>(l)];
      double quadratic = 0.0;
      if (l >= 1) {
        quadratic += 1.0;
        prob.q[static_cast<std::size_t>(bc)] += -2.0 * model.incoming_width[static_cast<std::size_t>(l)];
      }
      if (l <= in.tau_out_steps) quadratic += 1.0;
      if (quadratic > 0.0) prob.AddHessian(bc, bc, 2.0 * quadratic);
    }
  }
  return qp;
}

// The largest box around each planned input that the previous promise and
// the input bounds allow (worst-case, method.md 2.5).
std::vector<double> LargestBoxes(const DmpcParams& p, int k, const std::vector<double>& plan,
                                 const std::optional<Promise>& previous, bool nested, double cap) {
  std::vector<double> boxes(plan.size(), 0.0);
  for (std::size_t m = 1; m < plan.size(); ++m) {
    double lo = p.input_min_mps2;
    double hi = p.input_max_mps2;
    if (nested && previous) {
      const int index = k + static_cast<int>(m) - previous->sent_step;
      if (index >= 0 && index < static_cast<int>(previous->plan.size())) {
        lo = std::max(lo, previous->plan[static_cast<std::size_t>(index)] - previous->box[static_cast<std::size_t>(index)]);
        hi = std::min(hi, previous->plan[static_cast<std::size_t>(index)] + previous->box[static_cast<std::size_t>(index)]);
      }
    }
    boxes[m] = std::clamp(std::min(plan[m] - lo, hi - plan[m]), 0.0, cap);
  }
  return boxes;
}

// The fallback of last resort: the previous plan, shifted, which lies in the
// boxes already promised (method.md 2.5a: never apply an unsolved plan).
DmpcDecision PreviousPlan(const DmpcParams& p, int k, const std::optional<Promise>& previous) {
  DmpcDecision d;
  const auto h = static_cast<std::size_t>(p.horizon_steps);
  d.plan.assign(h, 0.0);
  d.box.assign(h, 0.0);
  if (previous) {
    for (std::size_t m = 0; m < h; ++m) {
      const int index = k + static_cast<int>(m) - previous->sent_step;
      if (index >= 0 && index < static_cast<int>(previous->plan.size())) {
        d.plan[m] = previous->plan[static_cast<std::size_t>(index)];
        d.box[m] = m == 0 ? 0.0 : previous->box[static_cast<std::size_t>(index)];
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

std::vector<Uncertainty> PredecessorUncertainty(const DmpcParams& params, const Message& message, int k) {
  std::vector<Uncertainty> list;
  for (int step = message.sent_step + 1; step <= k + params.horizon_steps - 1; ++step) {
    const int index = step - message.sent_step;
    Uncertainty u;
    u.step = step;
    if (index < static_cast<int>(message.plan.size())) {
      u.nominal_mps2 = message.plan[static_cast<std::size_t>(index)];
      u.half_width_mps2 = message.box[static_cast<std::size_t>(index)];
    } else {
      u.half_width_mps2 = params.full_range_mps2();
    }
    list.push_back(u);
  }
  return list;
}

std::vector<std::pair<int, int>> FeedbackPattern(const DmpcParams& params, int k, int sent_step,
                                                 const std::vector<int>& ages) {
  std::vector<std::pair<int, int>> pattern;
  for (int m = 0; m < params.horizon_steps; ++m) {
    const int age = m < static_cast<int>(ages.size()) ? ages[static_cast<std::size_t>(m)] : ages.back() + (m - static_cast<int>(ages.size()) + 1);
    const int newest_known = k + m - age;
    for (int step = sent_step + 1; step <= newest_known && step <= k + params.horizon_steps - 1; ++step) {
      pattern.push_back({m, step});
    }
  }
  return pattern;
}

DmpcDecision SolveFollower(const DmpcParams& params, const FollowerInputs& in, const QpSolver& solver) {
  if (static_cast<int>(in.ages.size()) < 1) throw std::invalid_argument("follower ages: expected at least 1, got 0");
  const FollowerModel model = BuildModel(params, in);
  const auto h = static_cast<std::size_t>(params.horizon_steps);
  DmpcDecision decision;

  // Stage 1: min J1 over (v, K); on failure the soft re-solve (method.md 2.5a).
  auto start = std::chrono::steady_clock::now();
  bool soft = false;
  FollowerQp stage1 = BuildFollowerQp(params, in, model, nullptr, false);
  QpResult result = solver.Solve(stage1.problem);
  if (!result.ok()) {
    soft = true;
    stage1 = BuildFollowerQp(params, in, model, nullptr, true);
    result = solver.Solve(stage1.problem);
  }
  decision.stage1_ms = Milliseconds(start);
  if (!result.ok()) {
    DmpcDecision fallback = PreviousPlan(params, in.k, in.own_previous);
    fallback.stage1_ms = decision.stage1_ms;
    return fallback;
  }
  decision.stage1 = soft ? StageStatus::kFallbackSoft : StageStatus::kSolved;
  for (std::size_t m = 0; m < h; ++m) decision.plan.push_back(result.x[static_cast<std::size_t>(stage1.v[m])]);
  for (std::size_t m = 0; m < h; ++m) decision.box.push_back(result.x[static_cast<std::size_t>(stage1.box[m])]);
  for (int c : stage1.slacks) decision.max_box_slack = std::max(decision.max_box_slack, result.x[static_cast<std::size_t>(c)]);
  auto read_feedback = [&decision](const FollowerQp& qp, const QpResult& r) {
    decision.feedback.clear();
    for (const auto& [key, column] : qp.k) decision.feedback.push_back({key.first, key.second, r.x[static_cast<std::size_t>(column)]});
  };
  read_feedback(stage1, result);

  if (in.has_follower && in.run_stage2) {
    // Stage 2: v fixed, min J2 over (K, b_Delta) (method.md 2.5).
    start = std::chrono::steady_clock::now();
    const FollowerQp stage2 = BuildFollowerQp(params, in, model, &decision.plan, soft);
    const QpResult second = solver.Solve(stage2.problem);
    decision.stage2_ms = Milliseconds(start);
    if (second.ok()) {
      decision.stage2 = StageStatus::kSolved;
      for (std::size_t m = 0; m < h; ++m) decision.box[m] = second.x[static_cast<std::size_t>(stage2.box[m])];
      for (std::size_t m = 0; m < h; ++m) decision.stage2_plan.push_back(second.x[static_cast<std::size_t>(stage2.v[m])]);
      read_feedback(stage2, second);
    } else {
      decision.stage2 = StageStatus::kFallbackPreviousPlan;  // stage 1's boxes stand: they are feasible
    }
  } else if (in.has_follower) {
    decision.box = LargestBoxes(params, in.k, decision.plan, in.own_previous, true, params.full_range_mps2());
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
  const bool nested = in.has_follower && in.own_previous.has_value();
  for (int m = 0; m < h; ++m) {
    double lo = params.input_min_mps2;
    double hi = params.input_max_mps2;
    if (nested) {
      const int index = in.k + m - in.own_previous->sent_step;
      if (index >= 0 && index < static_cast<int>(in.own_previous->plan.size())) {
        lo = std::max(lo, in.own_previous->plan[static_cast<std::size_t>(index)] - in.own_previous->box[static_cast<std::size_t>(index)]);
        hi = std::min(hi, in.own_previous->plan[static_cast<std::size_t>(index)] + in.own_previous->box[static_cast<std::size_t>(index)]);
      }
    }
    const double ref = in.reference_inputs[static_cast<std::size_t>(m)];
    z.push_back(prob.AddVariable(0.0, lo - ref, hi - ref));
    prob.AddHessian(z.back(), z.back(), 2.0 * params.weight_input);
  }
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
    return fallback;
  }
  for (int m = 0; m < h; ++m) {
    decision.plan.push_back(result.x[static_cast<std::size_t>(z[static_cast<std::size_t>(m)])] +
                            in.reference_inputs[static_cast<std::size_t>(m)]);
  }
  // Stage 2 in closed form: its objective is separable per box, so each box
  // is its target clipped to what nesting and the input bounds allow:
  // 0 while the follower cannot hear it yet (l <= tau_out), b_lead after.
  const std::vector<double> room = LargestBoxes(params, in.k, decision.plan, in.own_previous, nested, params.full_range_mps2());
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
