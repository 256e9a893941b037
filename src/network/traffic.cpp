#include "network/traffic.h"

#include <algorithm>

namespace tandem::network {
namespace {

// Keeps only the newest unpromised packets of each flow (docs/method.md 1.5:
// only the newest information matters; stale packets give way).
void SkipStale(RpncState& state, const RpncConfig& config) {
  std::vector<int> unpromised_seen(config.flows.size(), 0);
  for (auto it = state.active.rbegin(); it != state.active.rend(); ++it) {
    PacketRecord& record = state.packet(*it);
    if (record.current_promise_step || !record.scheduled()) continue;
    const bool flying = std::any_of(state.in_flight.begin(), state.in_flight.end(),
                                    [&](const InFlight& h) { return h.packet == record.id; });
    if (flying) continue;
    if (++unpromised_seen[static_cast<std::size_t>(record.flow)] > config.max_unpromised_per_flow) {
      record.outcome = PacketOutcome::kSkipped;
      ++state.counters.skipped;
    }
  }
  state.ForgetFinished();
}

// The link a best-effort attempt from `at` takes: the hop into the
// destination if it is free, else any free hop to a base station; -1 if none.
int FreeLink(const Topology& topology, const PacketRecord& record, int at, const std::vector<int>& load,
             const std::vector<bool>& available_now) {
  const auto& links = topology.links();
  int best = -1;
  for (const int j : topology.LinksFrom(at)) {
    const Link& link = links[static_cast<std::size_t>(j)];
    if (link.to == record.origin || link.wired()) continue;
    if (!available_now.empty() && !available_now[static_cast<std::size_t>(j)]) continue;
    if (link.to != record.destination && !IsBaseStation(topology, link.to)) continue;
    const bool free = std::all_of(link.groups.begin(), link.groups.end(), [&](int g) {
      return load[static_cast<std::size_t>(g)] < topology.groups()[static_cast<std::size_t>(g)].capacity;
    });
    if (!free) continue;
    if (best < 0 || link.to == record.destination) best = j;
  }
  return best;
}

}  // namespace

void CreatePackets(RpncState& state, const RpncConfig& config, int k) {
  for (std::size_t f = 0; f < config.flows.size(); ++f) {
    const FlowConfig& flow = config.flows[f];
    if (k % flow.period_steps != 0) continue;
    PacketRecord record;
    record.id = state.next_packet_id();
    record.flow = static_cast<int>(f);
    record.origin = flow.origin;
    record.destination = flow.destination;
    record.sent_step = k;
    record.node = flow.origin;
    std::optional<int> fixed_delay = flow.fixed_delay_steps;
    record.pinned = fixed_delay.has_value();
    if (const ForcedDelayConfig* forced = config.ForcedDelayOf(record.flow, k)) {
      fixed_delay = forced->delay_steps;
      record.forced = true;
    }
    if (fixed_delay) {
      record.predicted_arrival_step = record.current_promise_step = k + *fixed_delay;
    } else {
      // Its first promise was made when it was still future traffic.
      for (const auto& [sent, arrival] : state.planned_future[f]) {
        if (sent == k) record.predicted_arrival_step = record.current_promise_step = arrival;
      }
    }
    state.packets.push_back(record);
    state.active.push_back(record.id);
  }
  SkipStale(state, config);
}

void StartBestEffortHops(RpncState& state, const Topology& topology, int k, const std::vector<bool>& available_now) {
  const auto& links = topology.links();
  std::vector<int> load(topology.groups().size(), 0);
  std::vector<bool> busy_packet(state.packets.size(), false);  // by id - first_packet_id
  auto busy = [&](int id) { return busy_packet[static_cast<std::size_t>(id - state.first_packet_id)]; };
  for (const InFlight& hop : state.in_flight) {
    busy_packet[static_cast<std::size_t>(hop.packet - state.first_packet_id)] = true;
    if (k >= hop.end_step()) continue;
    for (int g : links[static_cast<std::size_t>(hop.link)].groups) ++load[static_cast<std::size_t>(g)];
  }
  std::vector<int> order(state.active.rbegin(), state.active.rend());
  auto staleness = [&](int id) { return k - state.held_sent_step(state.packet(id).flow); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return staleness(a) > staleness(b); });
  for (int id : order) {
    const PacketRecord& record = state.packet(id);
    if (!record.scheduled() || busy(id) || record.holds_active_promise()) continue;
    const int best = FreeLink(topology, record, record.node, load, available_now);
    if (best < 0) continue;
    for (int g : links[static_cast<std::size_t>(best)].groups) ++load[static_cast<std::size_t>(g)];
    state.hops.push_back({record.id, best, k, 1, 0, std::nullopt, true});
    state.in_flight.push_back({record.id, state.next_hop() - 1, best, k, 1, 0, true});
    ++state.counters.best_effort_hops;
  }
}

void CheckCapacity(RpncState& state, const Topology& topology, int k) {
  std::vector<int> load(topology.groups().size(), 0);
  for (const InFlight& hop : state.in_flight) {
    if (k < hop.start_step || k >= hop.end_step()) continue;
    for (int g : topology.links()[static_cast<std::size_t>(hop.link)].groups) ++load[static_cast<std::size_t>(g)];
  }
  for (std::size_t g = 0; g < load.size(); ++g) {
    if (load[g] > topology.groups()[g].capacity) ++state.counters.capacity_violations;
  }
}

void Deliver(RpncState& state, PacketRecord& record, int arrival_step) {
  record.arrival_step = arrival_step;
  record.outcome = PacketOutcome::kDelivered;
  const std::optional<int> newest = state.newest_delivered(record.flow);
  if (!newest || record.sent_step > *newest)
    state.held_since[static_cast<std::size_t>(record.flow)].push_back({arrival_step, record.sent_step});
}

void DropObsolete(RpncState& state) {
  for (int id : state.active) {
    PacketRecord& record = state.packet(id);
    const std::optional<int> newest = state.newest_delivered(record.flow);
    if (newest && *newest > record.sent_step) {
      record.outcome = PacketOutcome::kSuperseded;
      ++state.counters.superseded;
    }
  }
  state.in_flight.erase(
      std::remove_if(state.in_flight.begin(), state.in_flight.end(),
                     [&](const InFlight& h) { return state.packet(h.packet).outcome != PacketOutcome::kPending; }),
      state.in_flight.end());
  state.ForgetFinished();
}

}  // namespace tandem::network
