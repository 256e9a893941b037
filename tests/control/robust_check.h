#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "control/dmpc.h"

// The vertex check of the robust rows (docs/method.md 2.4), shared by the
// control tests and the closed-loop ones.
namespace tandem::control {

// The follower's closed loop over the horizon for one realisation of the
// predecessor's deviations du (one per PredecessorUncertainty entry): the
// largest excess over the relative-state box, the input bounds and its own
// promised boxes. This is the exact model, not SUMO.
inline double WorstExcess(const DmpcParams& p, const FollowerInputs& in, const DmpcDecision& d,
                          const std::vector<Uncertainty>& u, const std::vector<double>& du) {
  const double t = p.step_length_s;
  const Message& msg = in.predecessor;
  auto delta_at = [&](int step) {
    for (std::size_t i = 0; i < u.size(); ++i) {
      if (u[i].step == step) return du[i];
    }
    return 0.0;
  };
  // The nominal the uncertainty is centred on (beyond the message's horizon
  // 0, or the held last input, docs/method.md 2.6a); the message's own entry
  // where the list has none (up to its sending step).
  auto nominal_at = [&](int step) {
    for (const Uncertainty& x : u) {
      if (x.step == step) return x.nominal_mps2;
    }
    const int index = step - msg.sent_step;
    return index < static_cast<int>(msg.plan.size()) ? msg.plan[static_cast<std::size_t>(index)] : 0.0;
  };
  double pj = msg.position_m, vj = msg.speed_mps;
  for (int step = msg.sent_step; step < in.k; ++step) {
    const double a = nominal_at(step) + delta_at(step);
    pj += vj * t + 0.5 * t * t * a;
    vj += t * a;
  }
  double pi = in.position_m, vi = in.speed_mps;
  double excess = 0.0;
  for (int m = 0; m < p.horizon_steps; ++m) {
    double ui = d.plan[static_cast<std::size_t>(m)];
    for (const auto& g : d.feedback) {
      if (g.m == m) ui += g.value * delta_at(g.step);
    }
    excess = std::max({excess, ui - p.input_max_mps2, p.input_min_mps2 - ui,
                       std::abs(ui - d.plan[static_cast<std::size_t>(m)]) - d.box[static_cast<std::size_t>(m)]});
    const double aj = nominal_at(in.k + m) + delta_at(in.k + m);
    pj += vj * t + 0.5 * t * t * aj;
    vj += t * aj;
    pi += vi * t + 0.5 * t * t * ui;
    vi += t * ui;
    const double ep = pj - in.predecessor_length_m - p.desired_gap_m - p.time_headway_s * vi - pi;
    excess = std::max({excess, std::abs(ep) - p.box_position_m, std::abs(vj - vi) - p.box_speed_mps});
  }
  return excess;
}

// The largest WorstExcess over every vertex of the message's uncertainty box.
inline double WorstExcessAtTheVertices(const DmpcParams& p, const FollowerInputs& in, const DmpcDecision& d) {
  const auto u = PredecessorUncertainty(p, in.predecessor, in.k);
  double worst = 0.0;
  for (std::uint32_t vertex = 0; vertex < (1u << u.size()); ++vertex) {
    std::vector<double> du;
    for (std::size_t i = 0; i < u.size(); ++i)
      du.push_back(((vertex >> i) & 1u) ? u[i].half_width_mps2 : -u[i].half_width_mps2);
    worst = std::max(worst, WorstExcess(p, in, d, u, du));
  }
  return worst;
}

}  // namespace tandem::control
