#include <algorithm>

#include "network/schedule.h"

namespace tandem::network {
namespace {

PlanPacket FromRecord(const Topology& topology, const RpncState& state, const PacketRecord& record, int k) {
  PlanPacket p;
  p.record = record.id;
  p.flow = record.flow;
  p.sent_step = record.sent_step;
  p.node = record.node;
  if (record.holds_active_promise()) p.promise = *record.current_promise_step - k;
  for (const InFlight& hop : state.in_flight) {
    if (hop.packet != record.id) continue;
    const Link& link = topology.links()[static_cast<std::size_t>(hop.link)];
    p.available = hop.end_step() - k;
    p.node = link.to;
    if (link.to == record.destination) p.fixed_arrival = p.available;
  }
  return p;
}

}  // namespace

std::vector<PlanPacket> CollectPlan(const Topology& topology, const RpncConfig& config, const RpncState& state, int k) {
  std::vector<PlanPacket> plan;
  for (int id : state.active) {
    const PacketRecord& record = state.packet(id);
    if (record.scheduled()) plan.push_back(FromRecord(topology, state, record, k));
  }
  for (std::size_t f = 0; f < config.flows.size(); ++f) {
    const FlowConfig& flow = config.flows[f];
    if (flow.fixed_delay_steps) continue;
    for (int l = 1; l < config.horizon_steps; ++l) {
      const int sent = k + l;
      if (sent % flow.period_steps != 0 || config.ForcedDelayOf(static_cast<int>(f), sent)) continue;
      PlanPacket p;
      p.flow = static_cast<int>(f);
      p.sent_step = sent;
      p.node = flow.origin;
      p.available = l;
      for (const auto& [planned_sent, arrival] : state.planned_future[f]) {
        if (planned_sent == sent) p.promise = arrival - k;
      }
      plan.push_back(p);
    }
  }
  return plan;
}

std::vector<std::vector<int>> Occupancy(const Topology& topology, const RpncConfig& config, const RpncState& state,
                                        int k) {
  const int horizon = config.horizon_steps;
  std::vector<std::vector<int>> occupied(topology.groups().size(),
                                         std::vector<int>(static_cast<std::size_t>(horizon), 0));
  for (const InFlight& hop : state.in_flight) {
    const int end = std::min(hop.end_step() - k, horizon);
    for (int g : topology.links()[static_cast<std::size_t>(hop.link)].groups) {
      for (int t = 0; t < end; ++t) ++occupied[static_cast<std::size_t>(g)][static_cast<std::size_t>(t)];
    }
  }
  return occupied;
}

}  // namespace tandem::network
