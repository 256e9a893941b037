#include "control/follower_qp.h"

#include <algorithm>
#include <cmath>

namespace tandem::control {
namespace {

// A tiny cost K^2 keeps stage 1's feedback, which its objective does not
// decide, small and the solution unique. Quadratic, not on |K|, so that the
// |K| auxiliaries carry no cost and the dense solver's presolve takes them
// out (docs/method.md 2.5).
constexpr double kFeedbackRegularisation = 1e-6;

std::size_t At(int i) { return static_cast<std::size_t>(i); }

// How the follower's own input, applied `steps_after` steps before k + l,
// moves its position error there: its position, and with a time headway h
// its desired gap h v (docs/method.md 2.4a).
double OwnPositionGain(const DmpcParams& p, int steps_after) {
  return PositionGain(p.step_length_s, steps_after) + p.time_headway_s * p.step_length_s;
}

NominalError Nominal(const DmpcParams& p, const FollowerInputs& in) {
  const int h = p.horizon_steps;
  const double t = p.step_length_s;
  const Message& msg = in.predecessor;
  auto nominal_input = [&](int step) { return PredecessorInputAt(p, msg, step).input_mps2; };
  NominalError e;
  for (int l = 0; l <= h; ++l) {
    const int until = in.k + l;  // predecessor state at k + l
    double pj = msg.position_m + msg.speed_mps * (until - msg.sent_step) * t;
    double vj = msg.speed_mps;
    for (int step = msg.sent_step; step < until; ++step) {
      pj += nominal_input(step) * PositionGain(t, until - step);
      vj += nominal_input(step) * t;
    }
    e.c_position.push_back(pj - in.predecessor_length_m - p.desired_gap_m - p.time_headway_s * in.speed_mps -
                           (in.position_m + in.speed_mps * l * t));
    e.c_speed.push_back(vj - in.speed_mps);
    std::vector<double> gp(At(h), 0.0), gv(At(h), 0.0);
    for (int m = 0; m < l && m < h; ++m) {
      gp[At(m)] = OwnPositionGain(p, l - m);
      gv[At(m)] = t;
    }
    e.g_position.push_back(gp);
    e.g_speed.push_back(gv);
  }
  return e;
}

// The columns of K_{m,t} and |K_{m,t}| by (m, t), dense: building a stage
// looks them up about H^3 times, too often for a map at H = 20.
struct FeedbackColumns {
  int first_step{};
  int steps{};
  std::vector<int> k, abs;  // [m * steps + t - first_step], -1 where K_{m,t} is not in the pattern

  int K(int m, int step) const { return Index(m, step) < 0 ? -1 : k[At(Index(m, step))]; }
  int Abs(int m, int step) const { return Index(m, step) < 0 ? -1 : abs[At(Index(m, step))]; }
  int Index(int m, int step) const {
    return step < first_step || step >= first_step + steps ? -1 : m * steps + step - first_step;
  }
};

// v, and K with |K| (column a) through the rows a >= K, a >= -K; stage 1
// adds the cost 1e-6 K^2.
FeedbackColumns AddVariables(const DmpcParams& p, const FollowerModel& model, const FollowerQpSpec& spec,
                             FollowerQp& qp) {
  QpProblem& prob = qp.problem;
  const bool fixed = spec.stage == FollowerStage::kTwo;
  for (int m = 0; m < p.horizon_steps; ++m) {
    const double lo = fixed ? spec.fixed_plan[At(m)] : p.input_min_mps2;
    const double hi = fixed ? spec.fixed_plan[At(m)] : p.input_max_mps2;
    qp.v.push_back(prob.AddVariable(0.0, lo, hi));
  }
  FeedbackColumns columns;
  if (!model.pattern.empty()) {
    auto [low, high] = std::minmax_element(model.pattern.begin(), model.pattern.end(),
                                           [](const auto& a, const auto& b) { return a.second < b.second; });
    columns.first_step = low->second;
    columns.steps = high->second - low->second + 1;
  }
  columns.k.assign(At(p.horizon_steps * columns.steps), -1);
  columns.abs = columns.k;
  for (const auto& [m, step] : model.pattern) {
    const int kc = prob.AddVariable(0.0, -kQpInfinity, kQpInfinity);
    if (!fixed) prob.AddHessian(kc, kc, 2.0 * kFeedbackRegularisation);
    const int ac = prob.AddVariable(0.0, 0.0, kQpInfinity);
    qp.k[{m, step}] = kc;
    columns.k[At(columns.Index(m, step))] = kc;
    columns.abs[At(columns.Index(m, step))] = ac;
    const int r1 = prob.AddRow(0.0, kQpInfinity);
    prob.AddConstraint(r1, ac, 1.0);
    prob.AddConstraint(r1, kc, -1.0);
    const int r2 = prob.AddRow(0.0, kQpInfinity);
    prob.AddConstraint(r2, ac, 1.0);
    prob.AddConstraint(r2, kc, 1.0);
  }
  return columns;
}

// lo <= v_m -/+ b_Delta,m <= hi: the box around v_m within [lo, hi].
void AddBoxWithin(QpProblem& prob, int v, int box, double lo, double hi) {
  const int up = prob.AddRow(-kQpInfinity, hi);
  prob.AddConstraint(up, v, 1.0);
  prob.AddConstraint(up, box, 1.0);
  const int down = prob.AddRow(lo, kQpInfinity);
  prob.AddConstraint(down, v, 1.0);
  prob.AddConstraint(down, box, -1.0);
}

// b_Delta,m >= sum_t |K_{m,t}| b_t: the box it promises bounds its reaction
// set (docs/method.md 2.4), as the duality slack's Z_u b_delta does. It may
// be wider than the reaction: stage 2 balances it against the incoming box,
// so that a follower whose predecessor's inputs are known exactly for a
// while does not promise a zero box and pin its own future inputs. The box
// keeps within the input bounds and, nested, within its previous promise
// (docs/method.md 2.2).
void AddPromise(const DmpcParams& p, const FollowerInputs& in, const FollowerModel& model,
                const FeedbackColumns& columns, FollowerQp& qp) {
  QpProblem& prob = qp.problem;
  const int h = p.horizon_steps;
  std::vector<double> width(At(columns.steps), 0.0);  // b_t by t - first_step: the first entry of a step
  std::vector<bool> seen(At(columns.steps), false);
  for (const Uncertainty& u : model.uncertainty) {
    const int index = u.step - columns.first_step;
    if (index < 0 || index >= columns.steps || seen[At(index)]) continue;
    width[At(index)] = u.half_width_mps2;
    seen[At(index)] = true;
  }
  for (int m = 0; m < h; ++m) {
    const int bc = prob.AddVariable(0.0, 0.0, kQpInfinity);
    qp.box.push_back(bc);
    const int row = prob.AddRow(0.0, kQpInfinity);
    prob.AddConstraint(row, bc, 1.0);
    for (int index = 0; index < columns.steps; ++index) {
      const int ac = columns.Abs(m, columns.first_step + index);
      if (ac >= 0) prob.AddConstraint(row, ac, -width[At(index)]);
    }
  }
  for (int m = 0; m < h; ++m) AddBoxWithin(prob, qp.v[At(m)], qp.box[At(m)], p.input_min_mps2, p.input_max_mps2);
  if (!in.has_follower || !in.nest_promises || !in.own_previous) return;
  const Promise& prev = *in.own_previous;
  for (int m = 0; m < h; ++m) {
    const auto entry = EntryAt(prev, in.k + m);
    if (!entry) continue;
    AddBoxWithin(prob, qp.v[At(m)], qp.box[At(m)], entry->input_mps2 - entry->half_width_mps2,
                 entry->input_mps2 + entry->half_width_mps2);
  }
}

// One robust row pair of the relative-state box at k + l, for position or
// speed: |e_l(v)| + sum_t |G_{l,t}(K)| b_t <= bound (+ slack), G the
// coefficient of delta u_t, the predecessor's response minus the follower's
// through K (docs/method.md 2.4; the row-wise absolute-value form of the
// duality slack). |G| b is a constant where G does not depend on K, and an
// auxiliary w >= |G| where it does.
void AddRobustRows(const DmpcParams& p, const FollowerInputs& in, const FollowerModel& model,
                   const FeedbackColumns& columns, int l, bool position, StateBox state_box, FollowerQp& qp) {
  QpProblem& prob = qp.problem;
  const int h = p.horizon_steps;
  const double t = p.step_length_s;
  const NominalError& e = model.nominal;
  const double bound = position ? p.box_position_m : p.box_speed_mps;
  const double c = position ? e.c_position[At(l)] : e.c_speed[At(l)];
  const auto& g = position ? e.g_position[At(l)] : e.g_speed[At(l)];
  double constant_spread = 0.0;
  std::vector<std::pair<int, double>> spread;  // (w column, b_t)
  for (const Uncertainty& u : model.uncertainty) {
    if (u.step > in.k + l - 1 || u.half_width_mps2 <= 0.0) continue;
    const double own_pred = position ? PositionGain(t, in.k + l - u.step) : t;
    std::vector<std::pair<int, double>> k_terms;
    for (int m = 0; m < l && m < h; ++m) {
      const int kc = columns.K(m, u.step);
      if (kc >= 0) k_terms.push_back({kc, position ? OwnPositionGain(p, l - m) : t});
    }
    if (k_terms.empty()) {
      constant_spread += std::abs(own_pred) * u.half_width_mps2;
      continue;
    }
    const int w = prob.AddVariable(0.0, 0.0, kQpInfinity);
    for (const double sign : {1.0, -1.0}) {  // w >= +/-(own_pred - sum K coef)
      const int row = prob.AddRow(sign * own_pred, kQpInfinity);
      prob.AddConstraint(row, w, 1.0);
      for (const auto& [kc, coef] : k_terms) prob.AddConstraint(row, kc, sign * coef);
    }
    spread.push_back({w, u.half_width_mps2});
  }
  std::optional<int> slack;
  if (state_box == StateBox::kSoft) {
    slack = prob.AddVariable(0.0, 0.0, kQpInfinity);
    prob.AddHessian(*slack, *slack, 2.0 * p.slack_penalty);
    qp.slacks.push_back(*slack);
  }
  for (const double sign : {1.0, -1.0}) {  // +/- e: sign (c - g.v) + spread <= bound (+ slack)
    const int row = prob.AddRow(-kQpInfinity, bound - sign * c - constant_spread);
    for (int m = 0; m < h; ++m) {
      if (g[At(m)] != 0.0) prob.AddConstraint(row, qp.v[At(m)], -sign * g[At(m)]);
    }
    for (const auto& [w, width] : spread) prob.AddConstraint(row, w, width);
    if (slack) prob.AddConstraint(row, *slack, -1.0);
  }
}

// J1 (the paper's V1): sum_{l=1..H-1} q (e_l)^2 + Q_T (e_H)^2 + r sum_m v_m^2,
// with e_l = c_l - g_l . v, so (c - g.v)^2 adds 2 g g' to P and -2 c g to q.
// P's v block is summed here, in the order of the terms, and entered once.
void AddStage1Cost(const DmpcParams& p, const FollowerModel& model, FollowerQp& qp) {
  QpProblem& prob = qp.problem;
  const int h = p.horizon_steps;
  std::vector<double> block(At(h * h), 0.0);  // [a * h + b], a <= b
  for (int l = 1; l <= h; ++l) {
    const double scale = l == h ? p.terminal_scale : 1.0;
    for (const bool position : {true, false}) {
      const double weight = scale * (position ? p.weight_position : p.weight_speed);
      if (weight == 0.0) continue;
      const double c = position ? model.nominal.c_position[At(l)] : model.nominal.c_speed[At(l)];
      const auto& g = position ? model.nominal.g_position[At(l)] : model.nominal.g_speed[At(l)];
      for (int a = 0; a < h; ++a) {
        const double ga = g[At(a)];
        if (ga == 0.0) continue;
        prob.q[At(qp.v[At(a)])] += -2.0 * weight * c * ga;
        for (int b = a; b < h; ++b) {
          if (g[At(b)] != 0.0) block[At(a * h + b)] += 2.0 * weight * ga * g[At(b)];
        }
      }
    }
  }
  for (int m = 0; m < h; ++m) block[At(m * h + m)] += 2.0 * p.weight_input;
  for (int a = 0; a < h; ++a) {
    for (int b = a; b < h; ++b) {
      if (block[At(a * h + b)] != 0.0) prob.AddHessian(qp.v[At(a)], qp.v[At(b)], block[At(a * h + b)]);
    }
  }
}

// J2 (docs/method.md 2.5): sum_{l=1..H-1} (b_delta,l - b_Delta,l)^2 + sum_{l=0..tau_out} b_Delta,l^2.
void AddStage2Cost(const DmpcParams& p, const FollowerInputs& in, const FollowerModel& model, FollowerQp& qp) {
  QpProblem& prob = qp.problem;
  for (int l = 0; l < p.horizon_steps; ++l) {
    const int bc = qp.box[At(l)];
    double quadratic = 0.0;
    if (l >= 1) {
      quadratic += 1.0;
      prob.q[At(bc)] += -2.0 * model.incoming_width[At(l)];
    }
    if (l <= in.tau_out_steps) quadratic += 1.0;
    if (quadratic > 0.0) prob.AddHessian(bc, bc, 2.0 * quadratic);
  }
}

}  // namespace

FollowerModel BuildFollowerModel(const DmpcParams& p, const FollowerInputs& in) {
  const Message& msg = in.predecessor;
  FollowerModel model;
  model.s = msg.sent_step;
  model.uncertainty = PredecessorUncertainty(p, msg, in.k);
  if (p.disturbance_feedback) model.pattern = FeedbackPattern(p, in.k, msg.sent_step, in.ages);
  model.nominal = Nominal(p, in);
  for (int l = 0; l < p.horizon_steps; ++l) {
    // Nothing is uncertain up to the sending step; beyond the message's
    // horizon, the whole input range.
    const int step = in.k + l;
    double width = 0.0;
    if (step > msg.sent_step) width = PredecessorInputAt(p, msg, step).half_width_mps2;
    model.incoming_width.push_back(width);
  }
  return model;
}

void AddSpeedBounds(QpProblem& prob, double speed_mps, double step_s, const std::vector<int>& inputs,
                    const std::vector<double>& offsets, double max_speed_mps) {
  double lowest_mps = speed_mps;   // the speed after l steps at every column's lower bound
  double highest_mps = speed_mps;  // ... and at every upper bound
  double known_mps = speed_mps;    // the part of it the offsets fix
  for (std::size_t l = 1; l <= inputs.size(); ++l) {
    const int column = inputs[l - 1];
    lowest_mps += step_s * (prob.lower[At(column)] + offsets[l - 1]);
    highest_mps += step_s * (prob.upper[At(column)] + offsets[l - 1]);
    known_mps += step_s * offsets[l - 1];
    const bool can_reverse = lowest_mps < 0.0;
    // A vehicle already above the limit may take the steps its brakes need.
    const bool can_exceed = highest_mps > max_speed_mps && lowest_mps <= max_speed_mps;
    if (!can_reverse && !can_exceed) continue;
    const int row =
        prob.AddRow(can_reverse ? -known_mps : -kQpInfinity, can_exceed ? max_speed_mps - known_mps : kQpInfinity);
    for (std::size_t a = 0; a < l; ++a) prob.AddConstraint(row, inputs[a], step_s);
  }
}

FollowerQp BuildFollowerQp(const DmpcParams& p, const FollowerInputs& in, const FollowerModel& model,
                           const FollowerQpSpec& spec) {
  FollowerQp qp;
  const FeedbackColumns columns = AddVariables(p, model, spec, qp);
  if (spec.stage == FollowerStage::kOne) {
    AddSpeedBounds(qp.problem, in.speed_mps, p.step_length_s, qp.v, std::vector<double>(qp.v.size(), 0.0));
  }
  AddPromise(p, in, model, columns, qp);
  for (int l = 1; l <= p.horizon_steps; ++l) {
    for (const bool position : {true, false}) AddRobustRows(p, in, model, columns, l, position, spec.state_box, qp);
  }
  if (spec.stage == FollowerStage::kOne) {
    AddStage1Cost(p, model, qp);
  } else {
    AddStage2Cost(p, in, model, qp);
  }
  return qp;
}

}  // namespace tandem::control
