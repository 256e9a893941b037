#include <algorithm>
#include <map>

#include "network/schedule.h"

// The receding-horizon MILP of docs/method.md 1.5: variables, then the
// paper's constraint families (processability, constituency and
// reliability, consistency), each in its own function.
namespace tandem::network {
namespace {

struct MilpContext {
  const Topology& topology;
  const RpncConfig& config;
  const RpncState& state;
  int k;
  const std::vector<PlanPacket>& plan;
};

// A packet's weight in the objective: fresh packets and stale flows first.
double PacketWeight(const MilpContext& c, const PlanPacket& p) {
  const int horizon = c.config.horizon_steps;
  const double staleness = std::min(c.k - c.state.held_sent_step(p.flow), 2 * horizon);
  return 1.0 + c.config.freshness_weight * (p.sent_step - c.k + horizon) + c.config.staleness_weight * staleness;
}

// Vehicles do not relay: a packet moves from its origin or a base station,
// to a base station or its destination.
bool MayCarry(const Topology& topology, const FlowConfig& flow, const Link& link) {
  const bool from_ok = link.from == flow.origin || IsBaseStation(topology, link.from);
  const bool to_ok = link.to == flow.destination || IsBaseStation(topology, link.to);
  return from_ok && to_ok && link.to != flow.origin && link.from != flow.destination;
}

// A promised packet may keep the repetitions of the hop it was promised
// with. That hop met phi when the promise was made; a later look at the
// channel can only change which hops are best, not what was promised.
// Re-planning it with repetitions from a worse state would break promises
// that the original hop would have kept.
int CommittedRepetitions(const MilpContext& c, const PlanPacket& p, int link, int t, int reps) {
  if (!p.promise) return reps;
  const auto found = c.state.committed.find({p.flow, p.sent_step});
  if (found == c.state.committed.end()) return reps;
  for (const PlannedHop& planned : found->second) {
    if (planned.link == link && planned.start_step == c.k + t && (reps < 1 || planned.reps < reps)) reps = planned.reps;
  }
  return reps;
}

bool EverUsable(const RepetitionTable& reps, std::size_t link) {
  return std::any_of(reps[link].begin(), reps[link].end(), [](int r) { return r > 0; });
}

// The links each flow may use, in link order: its sender's links out, its
// receiver's links in, and the backhaul links from a base station the
// flow's packets can be at to one from which the receiver can be reached
// within the horizon (docs/method.md 1.7); the others could carry nothing
// to the receiver in time.
std::vector<std::vector<std::size_t>> Carriers(const MilpContext& c, const RepetitionTable& reps) {
  const auto& links = c.topology.links();
  const Topology& t = c.topology;
  std::vector<std::size_t> backhaul;
  for (std::size_t j = 0; j < links.size(); ++j) {
    if (links[j].wired()) backhaul.push_back(j);
  }
  std::vector<std::vector<int>> packet_nodes(c.config.flows.size());
  if (!backhaul.empty()) {
    for (const PlanPacket& p : c.plan) packet_nodes[static_cast<std::size_t>(p.flow)].push_back(p.node);
  }
  std::vector<std::vector<std::size_t>> carriers(c.config.flows.size());
  for (std::size_t f = 0; f < c.config.flows.size(); ++f) {
    const FlowConfig& flow = c.config.flows[f];
    std::vector<std::size_t>& mine = carriers[f];
    for (const std::size_t j : t.LinksFrom(flow.origin)) {
      if (!links[j].wired() && MayCarry(c.topology, flow, links[j])) mine.push_back(j);
    }
    for (const std::size_t j : t.LinksInto(flow.destination)) {
      if (!links[j].wired() && links[j].from != flow.origin && MayCarry(c.topology, flow, links[j])) mine.push_back(j);
    }
    if (!backhaul.empty()) {
      std::vector<bool> entry(c.topology.nodes().size(), false);
      std::vector<bool> exit(c.topology.nodes().size(), false);
      for (const std::size_t j : t.LinksFrom(flow.origin)) {
        if (EverUsable(reps, j)) entry[static_cast<std::size_t>(links[j].to)] = true;
      }
      for (int node : packet_nodes[f]) entry[static_cast<std::size_t>(node)] = true;
      for (const std::size_t j : t.LinksInto(flow.destination)) {
        if (EverUsable(reps, j)) exit[static_cast<std::size_t>(links[j].from)] = true;
      }
      for (std::size_t j : backhaul) {
        if (entry[static_cast<std::size_t>(links[j].from)] && exit[static_cast<std::size_t>(links[j].to)])
          mine.push_back(j);
      }
    }
    std::sort(mine.begin(), mine.end());
  }
  return carriers;
}

void AddHopVariables(const MilpContext& c, const RepetitionTable& reps, ScheduleMilp& milp) {
  const int horizon = c.config.horizon_steps;
  const auto& links = c.topology.links();
  const std::vector<std::vector<std::size_t>> carriers = Carriers(c, reps);
  for (std::size_t i = 0; i < c.plan.size(); ++i) {
    const PlanPacket& p = c.plan[i];
    if (p.fixed_arrival) continue;
    const FlowConfig& flow = c.config.flows[static_cast<std::size_t>(p.flow)];
    const double weight = PacketWeight(c, p);
    for (const std::size_t j : carriers[static_cast<std::size_t>(p.flow)]) {
      const Link& link = links[j];
      const int earliest = p.available + (link.from == p.node ? 0 : 1);
      for (int t = earliest; t < horizon; ++t) {
        const int r = CommittedRepetitions(c, p, static_cast<int>(j), t, reps[j][static_cast<std::size_t>(t)]);
        if (r < 1 || t + r > horizon) continue;
        const bool into_destination = link.to == flow.destination;
        // The packet costs 1 per step until it arrives, H + 1 if it does not
        // (a constant dropped here), so arriving at t + r saves H + 1 - (t + r).
        double cost = c.config.hop_step_cost * r;
        if (into_destination) cost -= weight * (horizon + 1 - (t + r));
        const int column = milp.problem.AddColumn(cost, 0.0, 1.0, true);
        milp.hops.push_back({static_cast<int>(i), static_cast<int>(j), t, r, column, into_destination});
      }
    }
  }
}

// Processability: a packet departs a node by t at most as often as it has
// arrived there by t (or starts there). A packet's hops are contiguous in
// milp.hops (AddHopVariables adds them packet by packet), so its rows are
// built from its own hops alone, node by node in ascending order.
void AddProcessability(const MilpContext& c, ScheduleMilp& milp) {
  const auto& links = c.topology.links();
  std::size_t first = 0;
  while (first < milp.hops.size()) {
    const int packet = milp.hops[first].plan_packet;
    std::size_t last = first;
    while (last < milp.hops.size() && milp.hops[last].plan_packet == packet) ++last;
    std::vector<int> nodes;
    for (std::size_t h = first; h < last; ++h) nodes.push_back(links[static_cast<std::size_t>(milp.hops[h].link)].from);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    const PlanPacket& p = c.plan[static_cast<std::size_t>(packet)];
    for (int node : nodes) {
      std::vector<const HopVariable*> leaving;
      std::vector<const HopVariable*> arriving;
      for (std::size_t h = first; h < last; ++h) {
        const Link& link = links[static_cast<std::size_t>(milp.hops[h].link)];
        if (link.from == node) leaving.push_back(&milp.hops[h]);
        if (link.to == node) arriving.push_back(&milp.hops[h]);
      }
      std::vector<int> starts;
      for (const HopVariable* h : leaving) starts.push_back(h->start);
      std::sort(starts.begin(), starts.end());
      starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
      for (int t : starts) {
        const double initially_here = (p.node == node && p.available <= t) ? 1.0 : 0.0;
        const int row = milp.problem.AddRow(-kMilpInfinity, initially_here);
        for (const HopVariable* h : leaving) {
          if (h->start <= t) milp.problem.Add(row, h->column, 1.0);
        }
        for (const HopVariable* h : arriving) {
          if (h->end() <= t) milp.problem.Add(row, h->column, -1.0);
        }
      }
    }
    first = last;
  }
}

// Constituency and reliability: a hop occupies its groups for all its
// repetitions (docs/method.md 1.5, constraint 1). The hops are bucketed by
// (group, step) in one pass, so building costs the hops' reservations, not
// groups x steps x hops.
void AddConstituency(const MilpContext& c, const std::vector<std::vector<int>>& occupied, ScheduleMilp& milp) {
  const auto& links = c.topology.links();
  const auto& groups = c.topology.groups();
  const auto horizon = static_cast<std::size_t>(c.config.horizon_steps);
  std::vector<std::vector<int>> columns(groups.size() * horizon);  // [g * H + t], in hop order
  for (const HopVariable& h : milp.hops) {
    for (int g : links[static_cast<std::size_t>(h.link)].groups) {
      for (int t = std::max(h.start, 0); t < h.end() && t < c.config.horizon_steps; ++t) {
        columns[static_cast<std::size_t>(g) * horizon + static_cast<std::size_t>(t)].push_back(h.column);
      }
    }
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t t = 0; t < horizon; ++t) {
      const std::vector<int>& here = columns[g * horizon + t];
      if (here.empty()) continue;
      const double free = groups[g].capacity - occupied[g][t];
      const int row = milp.problem.AddRow(-kMilpInfinity, std::max(0.0, free));
      for (int column : here) milp.problem.Add(row, column, 1.0);
    }
  }
}

// Each flow's plan packets and active records, in order: what the
// consistency rows of a flow look at.
struct ByFlow {
  std::vector<std::vector<const PlanPacket*>> plan;
  std::vector<std::vector<const PacketRecord*>> active;
};

ByFlow IndexByFlow(const MilpContext& c) {
  ByFlow index{std::vector<std::vector<const PlanPacket*>>(c.config.flows.size()),
               std::vector<std::vector<const PacketRecord*>>(c.config.flows.size())};
  for (const PlanPacket& p : c.plan) index.plan[static_cast<std::size_t>(p.flow)].push_back(&p);
  for (int id : c.state.active) {
    const PacketRecord& record = c.state.packet(id);
    index.active[static_cast<std::size_t>(record.flow)].push_back(&record);
  }
  return index;
}

// Whether information at least as new as `p` reaches its destination by
// its promise whatever the solve decides: a hop under way, or a pinned or
// forced packet.
bool PromiseAlreadyMet(const MilpContext& c, const ByFlow& index, const PlanPacket& p) {
  for (const PlanPacket* newer : index.plan[static_cast<std::size_t>(p.flow)]) {
    if (newer->sent_step < p.sent_step) continue;
    if (newer->fixed_arrival && *newer->fixed_arrival <= *p.promise) return true;
  }
  for (const PacketRecord* record : index.active[static_cast<std::size_t>(p.flow)]) {
    if (record->sent_step >= p.sent_step && !record->scheduled() && *record->current_promise_step - c.k <= *p.promise) {
      return true;
    }
  }
  return false;
}

// Consistency: information at least as new as each promised packet must
// reach its destination by the promised step; a penalised slack keeps the
// problem solvable when a worsened channel makes that impossible.
void AddConsistency(const MilpContext& c, ScheduleMilp& milp) {
  // flow -> its hops into the destination, in hop order
  std::vector<std::vector<const HopVariable*>> deliveries(c.config.flows.size());
  for (const HopVariable& h : milp.hops) {
    if (h.into_destination)
      deliveries[static_cast<std::size_t>(c.plan[static_cast<std::size_t>(h.plan_packet)].flow)].push_back(&h);
  }
  const ByFlow index = IndexByFlow(c);
  for (std::size_t i = 0; i < c.plan.size(); ++i) {
    const PlanPacket& p = c.plan[i];
    if (!p.promise || *p.promise < 1 || PromiseAlreadyMet(c, index, p)) continue;
    std::vector<int> columns;
    for (const HopVariable* h : deliveries[static_cast<std::size_t>(p.flow)]) {
      const PlanPacket& newer = c.plan[static_cast<std::size_t>(h->plan_packet)];
      if (newer.sent_step >= p.sent_step && h->end() <= *p.promise) columns.push_back(h->column);
    }
    const int slack = milp.problem.AddColumn(c.config.consistency_penalty, 0.0, 1.0, false);
    const int row = milp.problem.AddRow(1.0, kMilpInfinity);
    milp.problem.Add(row, slack, 1.0);
    for (int column : columns) milp.problem.Add(row, column, 1.0);
    milp.slacks.push_back({static_cast<int>(i), slack});
  }
}

}  // namespace

ScheduleMilp BuildScheduleMilp(const Topology& topology, const RpncConfig& config, const RpncState& state, int k,
                               const RepetitionTable& reps, const std::vector<PlanPacket>& plan,
                               const std::vector<std::vector<int>>& occupied) {
  const MilpContext context{topology, config, state, k, plan};
  ScheduleMilp milp;
  AddHopVariables(context, reps, milp);
  AddProcessability(context, milp);
  AddConstituency(context, occupied, milp);
  AddConsistency(context, milp);
  return milp;
}

}  // namespace tandem::network
