#include "network/schedule.h"

namespace tandem::network {
namespace {

struct Solution {
  std::vector<std::optional<int>> planned_arrival;  // relative, per plan packet
  std::vector<const HopVariable*> chosen;
  std::vector<bool> relaxed;
};

Solution ReadSolution(RpncState& state, const std::vector<PlanPacket>& plan, const ScheduleMilp& milp,
                      const MilpResult& result) {
  Solution s;
  s.relaxed.assign(plan.size(), false);
  for (const PlanPacket& p : plan) s.planned_arrival.push_back(p.fixed_arrival);
  if (!result.has_solution()) {
    ++state.counters.solver_fallbacks;
    return s;
  }
  for (const HopVariable& h : milp.hops) {
    if (result.x[static_cast<std::size_t>(h.column)] < 0.5) continue;
    s.chosen.push_back(&h);
    if (h.into_destination) s.planned_arrival[static_cast<std::size_t>(h.plan_packet)] = h.end();
  }
  for (const auto& [i, column] : milp.slacks) {
    if (result.x[static_cast<std::size_t>(column)] <= 0.5) continue;
    s.relaxed[static_cast<std::size_t>(i)] = true;
    ++state.counters.consistency_relaxations;
    if (const std::optional<int>& record = plan[static_cast<std::size_t>(i)].record)
      ++state.packet(*record).relaxations;
  }
  return s;
}

// Promises follow the plan: they may get earlier; later only after a
// failure (deactivated) or a relaxation (counted in ReadSolution).
void UpdatePromises(RpncState& state, const RpncConfig& config, int k, const std::vector<PlanPacket>& plan,
                    const Solution& s) {
  state.planned_future.assign(config.flows.size(), {});
  state.committed.clear();
  for (const HopVariable* h : s.chosen) {
    const PlanPacket& p = plan[static_cast<std::size_t>(h->plan_packet)];
    if (s.planned_arrival[static_cast<std::size_t>(h->plan_packet)]) {
      state.committed[{p.flow, p.sent_step}].push_back({h->link, k + h->start, h->reps});
    }
  }
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanPacket& p = plan[i];
    auto& future = state.planned_future[static_cast<std::size_t>(p.flow)];
    if (!s.planned_arrival[i]) {
      if (!p.record && p.promise) future.push_back({p.sent_step, *p.promise + k});
      continue;
    }
    const int arrival = k + *s.planned_arrival[i];
    if (!p.record) {
      future.push_back({p.sent_step, arrival});
      continue;
    }
    PacketRecord& record = state.packet(*p.record);
    if (!record.predicted_arrival_step) record.predicted_arrival_step = arrival;
    const bool may_move = !record.promise_active || !record.current_promise_step ||
                          arrival <= *record.current_promise_step || s.relaxed[i];
    if (may_move) record.current_promise_step = arrival;
    record.promise_active = true;
  }
}

}  // namespace

void ApplySchedule(RpncState& state, const RpncConfig& config, int k, const std::vector<PlanPacket>& plan,
                   const ScheduleMilp& milp, const MilpResult& result) {
  const Solution solution = ReadSolution(state, plan, milp, result);
  UpdatePromises(state, config, k, plan, solution);
  // The first step of the plan: the hops that start now.
  for (const HopVariable* h : solution.chosen) {
    if (h->start != 0) continue;
    const PlanPacket& p = plan[static_cast<std::size_t>(h->plan_packet)];
    // A hop that starts now is a real packet's: future packets are not sent yet.
    state.hops.push_back({p.record.value(), h->link, k, h->reps, 0, std::nullopt, false});
    state.in_flight.push_back({p.record.value(), state.next_hop() - 1, h->link, k, h->reps, 0, false});
  }
}

}  // namespace tandem::network
