#include "network/rpnc.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "network/reliability.h"

namespace tandem::network {
namespace {

bool IsBaseStation(const Topology& topology, int node);

}  // namespace

// A packet as one MILP solve sees it: a real packet, or one that a periodic
// flow will send within the horizon (method.md 1.5, known future traffic).
struct RpncNetwork::PlanPacket {
  int record{-1};  // index into packets_, or -1 for a future packet
  int flow{};
  int sent_step{};
  int node{};                            // where it is (or will be) available
  int available{};                       // relative step from which it is there
  std::optional<int> fixed_arrival;      // relative: an in-flight hop into the destination
  std::optional<int> promise;            // relative step it must arrive by (consistency)
};

struct RpncNetwork::HopVariable {
  int plan_packet{};
  int link{};
  int start{};
  int reps{};
  int column{};
  bool into_destination{false};
};

struct RpncNetwork::ScheduleMilp {
  MilpProblem problem;
  std::vector<HopVariable> hops;
  std::vector<std::pair<int, int>> slacks;  // (plan packet, slack column)
};

namespace {

bool IsBaseStation(const Topology& topology, int node) {
  return topology.nodes()[static_cast<std::size_t>(node)].kind == NodeKind::kBaseStation;
}

}  // namespace

std::string PacketOutcomeName(PacketOutcome outcome) {
  switch (outcome) {
    case PacketOutcome::kPending: return "pending";
    case PacketOutcome::kDelivered: return "delivered";
    case PacketOutcome::kSuperseded: return "superseded";
    case PacketOutcome::kSkipped: return "skipped";
  }
  return "pending";
}

RpncNetwork::RpncNetwork(Topology topology, RpncConfig config, std::uint64_t seed, std::unique_ptr<MilpSolver> solver)
    : topology_(std::move(topology)),
      config_(std::move(config)),
      channel_(config_.chain, static_cast<int>(topology_.links().size()), seed),
      solver_(std::move(solver)) {
  if (config_.horizon_steps < 1) throw std::invalid_argument("R-PNC horizon: expected >= 1 step");
  if (!(config_.phi > 0.0 && config_.phi < 1.0)) throw std::invalid_argument("R-PNC phi: expected a value in (0, 1)");
  const std::size_t flows = config_.flows.size();
  predictions_.resize(flows);
  newest_delivered_.resize(flows);
  planned_future_.resize(flows);
}

std::optional<int> RpncNetwork::NewestDeliveredSentStep(int flow) const {
  return newest_delivered_.at(static_cast<std::size_t>(flow));
}

double RpncNetwork::SuccessFactor(int link, const std::vector<NodePosition>& positions) const {
  if (!config_.path_loss.enabled) return 1.0;
  const Link& l = topology_.links()[static_cast<std::size_t>(link)];
  const NodePosition& a = positions.at(static_cast<std::size_t>(l.from));
  const NodePosition& b = positions.at(static_cast<std::size_t>(l.to));
  return config_.path_loss.Factor(std::hypot(a.x_m - b.x_m, a.y_m - b.y_m));
}

void RpncNetwork::Step(int k, const std::vector<NodePosition>& positions) {
  if (positions.size() != topology_.nodes().size()) {
    throw std::invalid_argument("R-PNC positions: expected " + std::to_string(topology_.nodes().size()) + ", got " +
                                std::to_string(positions.size()));
  }
  CreatePackets(k);
  Schedule(k, RepetitionTable(positions));
  StartBestEffortHops(k);
  CheckCapacity(k);
  Transmit(k, positions);
  DropObsolete();
  channel_.Advance();
}

void RpncNetwork::CreatePackets(int k) {
  for (std::size_t f = 0; f < config_.flows.size(); ++f) {
    const FlowConfig& flow = config_.flows[f];
    if (k % flow.period_steps != 0) continue;
    PacketRecord record;
    record.id = static_cast<int>(packets_.size());
    record.flow = static_cast<int>(f);
    record.origin = flow.origin;
    record.destination = flow.destination;
    record.sent_step = k;
    std::optional<int> fixed_delay = flow.fixed_delay_steps;
    record.pinned = fixed_delay.has_value();
    for (const ForcedDelayConfig& forced : config_.forced_delays) {
      if (forced.flow == record.flow && forced.sent_step == k) {
        fixed_delay = forced.delay_steps;
        record.forced = true;
      }
    }
    if (fixed_delay) {
      record.predicted_arrival_step = k + *fixed_delay;
      record.current_promise_step = record.predicted_arrival_step;
    } else {
      // Its first promise was made when it was still future traffic.
      for (const auto& [sent, arrival] : planned_future_[f]) {
        if (sent == k) record.predicted_arrival_step = record.current_promise_step = arrival;
      }
    }
    packets_.push_back(record);
    states_.push_back({flow.origin, true});
    active_.push_back(record.id);
  }
  // Keep only the newest unpromised packets of each flow (method.md 1.5:
  // only the newest information matters; stale packets give way).
  std::vector<int> unpromised_seen(config_.flows.size(), 0);
  for (auto it = active_.rbegin(); it != active_.rend(); ++it) {
    PacketRecord& record = packets_[static_cast<std::size_t>(*it)];
    if (record.current_promise_step || record.pinned || record.forced) continue;
    const bool flying = std::any_of(in_flight_.begin(), in_flight_.end(), [&](const InFlight& h) { return h.packet == record.id; });
    if (flying) continue;
    if (++unpromised_seen[static_cast<std::size_t>(record.flow)] > config_.max_unpromised_per_flow) {
      record.outcome = PacketOutcome::kSkipped;
      ++counters_.skipped;
    }
  }
  active_.erase(std::remove_if(active_.begin(), active_.end(),
                               [&](int id) { return packets_[static_cast<std::size_t>(id)].outcome != PacketOutcome::kPending; }),
                active_.end());
}

std::vector<std::vector<int>> RpncNetwork::RepetitionTable(const std::vector<NodePosition>& positions) const {
  const int horizon = config_.horizon_steps;
  std::vector<std::vector<int>> table(topology_.links().size(), std::vector<int>(static_cast<std::size_t>(horizon), 0));
  // phi is the end-to-end reliability of a delivery. A path through a base
  // station has two hops over independent channels, so each of its hops is
  // scheduled with sqrt(phi); a direct vehicle-to-vehicle hop with phi.
  const double phi_via_base_station = std::sqrt(config_.phi);
  for (std::size_t j = 0; j < table.size(); ++j) {
    const Link& link = topology_.links()[j];
    const bool touches_base_station = IsBaseStation(topology_, link.from) || IsBaseStation(topology_, link.to);
    const double phi_hop = touches_base_station ? phi_via_base_station : config_.phi;
    const Dtmc chain = ScaleSuccess(channel_.chain(), SuccessFactor(static_cast<int>(j), positions));
    Eigen::RowVectorXd pi = channel_.KnownDistribution(static_cast<int>(j));
    for (int t = 0; t < horizon; ++t) {
      // r_{k+t}^j with pi_{k+t} = pi_k P^t (method.md 1.2, 1.3); a hop must
      // end within the horizon.
      const auto r = Repetitions(chain, pi, phi_hop, horizon - t);
      table[j][static_cast<std::size_t>(t)] = r.value_or(0);
      pi = pi * chain.transition;
    }
  }
  return table;
}

std::vector<std::vector<int>> RpncNetwork::Occupancy(int k) const {
  const int horizon = config_.horizon_steps;
  const auto& links = topology_.links();
  const auto& groups = topology_.groups();
  // Reservations of hops already under way stay fixed (processability).
  std::vector<std::vector<int>> occupied(groups.size(), std::vector<int>(static_cast<std::size_t>(horizon), 0));
  for (const InFlight& hop : in_flight_) {
    const int end = std::min(hop.start_step + hop.reserved_steps - k, horizon);
    for (int g : links[static_cast<std::size_t>(hop.link)].groups) {
      for (int t = 0; t < end; ++t) ++occupied[static_cast<std::size_t>(g)][static_cast<std::size_t>(t)];
    }
  }

  return occupied;
}

std::vector<RpncNetwork::PlanPacket> RpncNetwork::CollectPlan(int k) const {
  const int horizon = config_.horizon_steps;
  const auto& links = topology_.links();
  // The packets of this solve.
  std::vector<PlanPacket> plan;
  for (int id : active_) {
    const PacketRecord& record = packets_[static_cast<std::size_t>(id)];
    if (record.pinned || record.forced) continue;
    PlanPacket p;
    p.record = id;
    p.flow = record.flow;
    p.sent_step = record.sent_step;
    p.node = states_[static_cast<std::size_t>(id)].node;
    if (states_[static_cast<std::size_t>(id)].promise_active && record.current_promise_step) {
      p.promise = *record.current_promise_step - k;
    }
    for (const InFlight& hop : in_flight_) {
      if (hop.packet != id) continue;
      const Link& link = links[static_cast<std::size_t>(hop.link)];
      p.available = hop.start_step + hop.reserved_steps - k;
      p.node = link.to;
      if (link.to == record.destination) p.fixed_arrival = p.available;
    }
    plan.push_back(p);
  }
  for (std::size_t f = 0; f < config_.flows.size(); ++f) {
    const FlowConfig& flow = config_.flows[f];
    if (flow.fixed_delay_steps) continue;
    for (int l = 1; l < horizon; ++l) {
      const int sent = k + l;
      if (sent % flow.period_steps != 0) continue;
      const bool forced = std::any_of(config_.forced_delays.begin(), config_.forced_delays.end(), [&](const auto& fd) {
        return fd.flow == static_cast<int>(f) && fd.sent_step == sent;
      });
      if (forced) continue;
      PlanPacket p;
      p.flow = static_cast<int>(f);
      p.sent_step = sent;
      p.node = flow.origin;
      p.available = l;
      for (const auto& [planned_sent, arrival] : planned_future_[f]) {
        if (planned_sent == sent) p.promise = arrival - k;
      }
      plan.push_back(p);
    }
  }

  return plan;
}

RpncNetwork::ScheduleMilp RpncNetwork::BuildMilp(int k, const std::vector<std::vector<int>>& reps,
                                                  const std::vector<PlanPacket>& plan,
                                                  const std::vector<std::vector<int>>& occupied) const {
  const int horizon = config_.horizon_steps;
  const auto& links = topology_.links();
  const auto& groups = topology_.groups();
  ScheduleMilp milp;
  MilpProblem& problem = milp.problem;
  std::vector<HopVariable>& hops = milp.hops;
  std::vector<std::pair<int, int>>& slacks = milp.slacks;
  // Variables: y = 1 if the packet starts a hop over the link at step t.
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanPacket& p = plan[i];
    if (p.fixed_arrival) continue;
    const FlowConfig& flow = config_.flows[static_cast<std::size_t>(p.flow)];
    const int held = newest_delivered_[static_cast<std::size_t>(p.flow)].value_or(-1);
    const double staleness = std::min(k - held, 2 * horizon);
    const double weight =
        1.0 + config_.freshness_weight * (p.sent_step - k + horizon) + config_.staleness_weight * staleness;
    for (std::size_t j = 0; j < links.size(); ++j) {
      const Link& link = links[j];
      // Vehicles do not relay: a packet moves from its origin or a base
      // station, to a base station or its destination.
      const bool from_ok = link.from == flow.origin || IsBaseStation(topology_, link.from);
      const bool to_ok = link.to == flow.destination || IsBaseStation(topology_, link.to);
      if (!from_ok || !to_ok || link.to == flow.origin || link.from == flow.destination) continue;
      const int earliest = p.available + (link.from == p.node ? 0 : 1);
      for (int t = earliest; t < horizon; ++t) {
        int r = reps[j][static_cast<std::size_t>(t)];
        // A promised packet may keep the repetitions of the hop it was
        // promised with. That hop met phi when the promise was made; a later
        // look at the channel can only change which hops are best, not what
        // was promised. Re-planning it with repetitions from a worse state
        // would break promises that the original hop would have kept.
        if (p.promise) {
          const auto found = committed_.find({p.flow, p.sent_step});
          if (found != committed_.end()) {
            for (const PlannedHop& c : found->second) {
              if (c.link == static_cast<int>(j) && c.start_step == k + t && (r < 1 || c.reps < r)) r = c.reps;
            }
          }
        }
        if (r < 1 || t + r > horizon) continue;
        const bool into_destination = link.to == flow.destination;
        // The packet costs 1 per step until it arrives, H + 1 if it does not
        // (a constant dropped here), so arriving at t + r saves H + 1 - (t + r).
        double cost = config_.hop_step_cost * r;
        if (into_destination) cost -= weight * (horizon + 1 - (t + r));
        const int column = problem.AddColumn(cost, 0.0, 1.0, true);
        hops.push_back({static_cast<int>(i), static_cast<int>(j), t, r, column, into_destination});
      }
    }
  }

  // Processability: a packet departs a node by t at most as often as it has
  // arrived there by t (or starts there).
  std::map<std::pair<int, int>, std::vector<const HopVariable*>> departures;  // (plan packet, node)
  std::map<std::pair<int, int>, std::vector<const HopVariable*>> arrivals;
  for (const HopVariable& h : hops) {
    departures[{h.plan_packet, links[static_cast<std::size_t>(h.link)].from}].push_back(&h);
    arrivals[{h.plan_packet, links[static_cast<std::size_t>(h.link)].to}].push_back(&h);
  }
  for (const auto& [key, leaving] : departures) {
    const PlanPacket& p = plan[static_cast<std::size_t>(key.first)];
    std::vector<int> starts;
    for (const HopVariable* h : leaving) starts.push_back(h->start);
    std::sort(starts.begin(), starts.end());
    starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
    for (int t : starts) {
      const double initially_here = (p.node == key.second && p.available <= t) ? 1.0 : 0.0;
      const int row = problem.AddRow(-kMilpInfinity, initially_here);
      for (const HopVariable* h : leaving) {
        if (h->start <= t) problem.Add(row, h->column, 1.0);
      }
      for (const HopVariable* h : arrivals[key]) {
        if (h->start + h->reps <= t) problem.Add(row, h->column, -1.0);
      }
    }
  }

  // Constituency and reliability: a hop occupies its groups for all its
  // repetitions (method.md 1.5, constraint 1).
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (int t = 0; t < horizon; ++t) {
      std::vector<int> columns;
      for (const HopVariable& h : hops) {
        const auto& link_groups = links[static_cast<std::size_t>(h.link)].groups;
        if (h.start <= t && t < h.start + h.reps &&
            std::find(link_groups.begin(), link_groups.end(), static_cast<int>(g)) != link_groups.end()) {
          columns.push_back(h.column);
        }
      }
      if (columns.empty()) continue;
      const double free = groups[g].capacity - occupied[g][static_cast<std::size_t>(t)];
      const int row = problem.AddRow(-kMilpInfinity, std::max(0.0, free));
      for (int c : columns) problem.Add(row, c, 1.0);
    }
  }

  // Consistency: information at least as new as each promised packet must
  // reach its destination by the promised step; a penalised slack keeps the
  // problem solvable when a worsened channel makes that impossible.
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanPacket& p = plan[i];
    if (!p.promise || *p.promise < 1) continue;
    bool already_met = false;
    std::vector<int> columns;
    for (std::size_t q = 0; q < plan.size(); ++q) {
      const PlanPacket& newer = plan[q];
      if (newer.flow != p.flow || newer.sent_step < p.sent_step) continue;
      if (newer.fixed_arrival && *newer.fixed_arrival <= *p.promise) already_met = true;
    }
    for (int id : active_) {
      const PacketRecord& record = packets_[static_cast<std::size_t>(id)];
      if (record.flow == p.flow && record.sent_step >= p.sent_step && (record.pinned || record.forced) &&
          *record.current_promise_step - k <= *p.promise) {
        already_met = true;
      }
    }
    if (already_met) continue;
    for (const HopVariable& h : hops) {
      const PlanPacket& newer = plan[static_cast<std::size_t>(h.plan_packet)];
      if (h.into_destination && newer.flow == p.flow && newer.sent_step >= p.sent_step &&
          h.start + h.reps <= *p.promise) {
        columns.push_back(h.column);
      }
    }
    const int slack = problem.AddColumn(config_.consistency_penalty, 0.0, 1.0, false);
    const int row = problem.AddRow(1.0, kMilpInfinity);
    problem.Add(row, slack, 1.0);
    for (int c : columns) problem.Add(row, c, 1.0);
    slacks.push_back({static_cast<int>(i), slack});
  }

  return milp;
}

void RpncNetwork::Schedule(int k, const std::vector<std::vector<int>>& reps) {
  const std::vector<PlanPacket> plan = CollectPlan(k);
  const ScheduleMilp milp = BuildMilp(k, reps, plan, Occupancy(k));
  const MilpProblem& problem = milp.problem;
  const std::vector<HopVariable>& hops = milp.hops;
  const std::vector<std::pair<int, int>>& slacks = milp.slacks;
  RpncStepStats stats;
  stats.binaries = static_cast<int>(hops.size());
  stats.rows = problem.rows();
  const MilpResult result = solver_->Solve(problem);
  stats.status = result.status;
  stats.branch_and_bound = !result.by_relaxation;
  stats.solve_ms = result.solve_time_s * 1e3;
  step_stats_.push_back(stats);

  std::vector<std::optional<int>> planned_arrival(plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) planned_arrival[i] = plan[i].fixed_arrival;
  std::vector<const HopVariable*> chosen;
  std::vector<bool> relaxed(plan.size(), false);
  if (result.has_solution()) {
    for (const HopVariable& h : hops) {
      if (result.x[static_cast<std::size_t>(h.column)] < 0.5) continue;
      chosen.push_back(&h);
      if (h.into_destination) planned_arrival[static_cast<std::size_t>(h.plan_packet)] = h.start + h.reps;
    }
    for (const auto& [i, column] : slacks) {
      if (result.x[static_cast<std::size_t>(column)] > 0.5) {
        relaxed[static_cast<std::size_t>(i)] = true;
        ++counters_.consistency_relaxations;
        const int record = plan[static_cast<std::size_t>(i)].record;
        if (record >= 0) ++packets_[static_cast<std::size_t>(record)].relaxations;
      }
    }
  } else {
    // Fallback: no new hops this step; reservations and promises stand.
    ++counters_.solver_fallbacks;
  }

  // Promises follow the plan: they may get earlier; later only after a
  // failure (deactivated) or a relaxation (counted above).
  planned_future_.assign(config_.flows.size(), {});
  committed_.clear();
  for (const HopVariable* h : chosen) {
    const PlanPacket& p = plan[static_cast<std::size_t>(h->plan_packet)];
    if (planned_arrival[static_cast<std::size_t>(h->plan_packet)]) {
      committed_[{p.flow, p.sent_step}].push_back({h->link, k + h->start, h->reps});
    }
  }
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanPacket& p = plan[i];
    if (!planned_arrival[i]) {
      if (p.record < 0 && p.promise) planned_future_[static_cast<std::size_t>(p.flow)].push_back({p.sent_step, *p.promise + k});
      continue;
    }
    const int arrival = k + *planned_arrival[i];
    if (p.record < 0) {
      planned_future_[static_cast<std::size_t>(p.flow)].push_back({p.sent_step, arrival});
      continue;
    }
    PacketRecord& record = packets_[static_cast<std::size_t>(p.record)];
    PacketState& state = states_[static_cast<std::size_t>(p.record)];
    if (!record.predicted_arrival_step) record.predicted_arrival_step = arrival;
    const bool may_move = !state.promise_active || !record.current_promise_step ||
                          arrival <= *record.current_promise_step || relaxed[i];
    if (may_move) record.current_promise_step = arrival;
    state.promise_active = true;
  }

  // Apply the first step of the plan: hops starting now.
  for (const HopVariable* h : chosen) {
    if (h->start != 0) continue;
    const PlanPacket& p = plan[static_cast<std::size_t>(h->plan_packet)];
    hops_.push_back({p.record, h->link, k, h->reps, 0, std::nullopt, false});
    in_flight_.push_back({p.record, static_cast<int>(hops_.size()) - 1, h->link, k, h->reps, 0, false});
  }

  Publish(k);
}

void RpncNetwork::Publish(int k) {
  const int horizon = config_.horizon_steps;
  // Publish (method.md 1.6).
  for (std::size_t f = 0; f < config_.flows.size(); ++f) {
    const FlowConfig& flow = config_.flows[f];
    std::vector<std::pair<int, int>> known;  // (sent step, arrival step)
    for (int id : active_) {
      const PacketRecord& record = packets_[static_cast<std::size_t>(id)];
      if (record.flow == static_cast<int>(f) && record.current_promise_step && states_[static_cast<std::size_t>(id)].promise_active) {
        known.push_back({record.sent_step, *record.current_promise_step});
      }
    }
    known.insert(known.end(), planned_future_[f].begin(), planned_future_[f].end());
    for (int l = 1; l < horizon; ++l) {
      const int sent = k + l;
      if (sent % flow.period_steps != 0) continue;
      if (flow.fixed_delay_steps) known.push_back({sent, sent + *flow.fixed_delay_steps});
      for (const ForcedDelayConfig& forced : config_.forced_delays) {
        if (forced.flow == static_cast<int>(f) && forced.sent_step == sent) known.push_back({sent, sent + forced.delay_steps});
      }
    }
    FlowPrediction& prediction = predictions_[f];
    prediction.tau_steps.reset();
    for (const auto& [sent, arrival] : known) {
      if (sent == k) prediction.tau_steps = arrival - k;
    }
    prediction.age_steps.assign(static_cast<std::size_t>(horizon), 0);
    // Before any delivery a receiver holds only the common initial state,
    // taken as sent at step -1.
    const int held = newest_delivered_[f].value_or(-1);
    for (int l = 0; l < horizon; ++l) {
      int newest = held;
      for (const auto& [sent, arrival] : known) {
        if (arrival <= k + l) newest = std::max(newest, sent);
      }
      prediction.age_steps[static_cast<std::size_t>(l)] = k + l - newest;
    }
  }
}

// Where no reliable schedule fits in the horizon (a bad channel), the plan
// leaves packets waiting and resources idle. A packet that the plan does not
// move now, newest first, may then try one attempt on a link whose groups
// are all free this step. It makes no promise, and so breaks none; a success
// only makes the receiver's information fresher.
void RpncNetwork::StartBestEffortHops(int k) {
  const auto& links = topology_.links();
  std::vector<int> load(topology_.groups().size(), 0);
  std::vector<bool> busy_packet(packets_.size(), false);
  for (const InFlight& hop : in_flight_) {
    busy_packet[static_cast<std::size_t>(hop.packet)] = true;
    if (k >= hop.start_step + hop.reserved_steps) continue;
    for (int g : links[static_cast<std::size_t>(hop.link)].groups) ++load[static_cast<std::size_t>(g)];
  }
  // The stalest flow first, so that no flow starves; within a flow the
  // newest packet.
  std::vector<int> order(active_.rbegin(), active_.rend());
  auto staleness = [&](int id) {
    const PacketRecord& record = packets_[static_cast<std::size_t>(id)];
    return k - newest_delivered_[static_cast<std::size_t>(record.flow)].value_or(-1);
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return staleness(a) > staleness(b); });
  for (int id : order) {
    const PacketRecord& record = packets_[static_cast<std::size_t>(id)];
    if (record.pinned || record.forced || busy_packet[static_cast<std::size_t>(id)]) continue;
    if (record.current_promise_step && states_[static_cast<std::size_t>(id)].promise_active) continue;
    const int at = states_[static_cast<std::size_t>(id)].node;
    // Prefer the hop into the destination, then any hop to a base station.
    int best = -1;
    for (std::size_t j = 0; j < links.size(); ++j) {
      const Link& link = links[j];
      if (link.from != at || link.to == record.origin) continue;
      if (link.to != record.destination && !IsBaseStation(topology_, link.to)) continue;
      const bool free = std::all_of(link.groups.begin(), link.groups.end(), [&](int g) {
        return load[static_cast<std::size_t>(g)] < topology_.groups()[static_cast<std::size_t>(g)].capacity;
      });
      if (!free) continue;
      if (best < 0 || link.to == record.destination) best = static_cast<int>(j);
    }
    if (best < 0) continue;
    for (int g : links[static_cast<std::size_t>(best)].groups) ++load[static_cast<std::size_t>(g)];
    hops_.push_back({record.id, best, k, 1, 0, std::nullopt, true});
    in_flight_.push_back({record.id, static_cast<int>(hops_.size()) - 1, best, k, 1, 0, true});
    ++counters_.best_effort_hops;
  }
}

void RpncNetwork::CheckCapacity(int k) {
  std::vector<int> load(topology_.groups().size(), 0);
  for (const InFlight& hop : in_flight_) {
    if (k < hop.start_step || k >= hop.start_step + hop.reserved_steps) continue;
    for (int g : topology_.links()[static_cast<std::size_t>(hop.link)].groups) ++load[static_cast<std::size_t>(g)];
  }
  for (std::size_t g = 0; g < load.size(); ++g) {
    if (load[g] > topology_.groups()[g].capacity) ++counters_.capacity_violations;
  }
}

void RpncNetwork::Transmit(int k, const std::vector<NodePosition>& positions) {
  auto deliver = [&](PacketRecord& record, int arrival_step) {
    record.arrival_step = arrival_step;
    record.outcome = PacketOutcome::kDelivered;
    auto& newest = newest_delivered_[static_cast<std::size_t>(record.flow)];
    newest = std::max(newest.value_or(record.sent_step), record.sent_step);
  };
  std::vector<InFlight> still_flying;
  for (InFlight& hop : in_flight_) {
    const Link& link = topology_.links()[static_cast<std::size_t>(hop.link)];
    HopRecord& hop_record = hops_[static_cast<std::size_t>(hop.hop_record)];
    PacketRecord& record = packets_[static_cast<std::size_t>(hop.packet)];
    ++hop.attempts;
    hop_record.attempts = hop.attempts;
    if (channel_.AttemptSucceeds(hop.link, SuccessFactor(hop.link, positions))) {
      hop_record.success_step = k;
      states_[static_cast<std::size_t>(hop.packet)].node = link.to;
      if (link.to == record.destination) deliver(record, k + 1);
      continue;
    }
    if (hop.attempts >= hop.reserved_steps && hop.best_effort) continue;  // it promised nothing
    if (hop.attempts >= hop.reserved_steps) {
      // Every reserved attempt failed (probability <= 1 - phi): the promise
      // is broken, and its consistency constraint is deactivated.
      ++record.failures;
      ++counters_.consistency_deactivations;
      states_[static_cast<std::size_t>(hop.packet)].promise_active = false;
      continue;
    }
    still_flying.push_back(hop);
  }
  in_flight_ = std::move(still_flying);
  for (int id : active_) {
    PacketRecord& record = packets_[static_cast<std::size_t>(id)];
    if ((record.pinned || record.forced) && *record.current_promise_step == k + 1) deliver(record, k + 1);
  }
  active_.erase(std::remove_if(active_.begin(), active_.end(),
                               [&](int id) { return packets_[static_cast<std::size_t>(id)].outcome != PacketOutcome::kPending; }),
                active_.end());
}

void RpncNetwork::DropObsolete() {
  // A packet is obsolete once a newer packet of its flow has been delivered.
  for (int id : active_) {
    PacketRecord& record = packets_[static_cast<std::size_t>(id)];
    const auto& newest = newest_delivered_[static_cast<std::size_t>(record.flow)];
    if (newest && *newest > record.sent_step) {
      record.outcome = PacketOutcome::kSuperseded;
      ++counters_.superseded;
    }
  }
  in_flight_.erase(std::remove_if(in_flight_.begin(), in_flight_.end(),
                                  [&](const InFlight& h) {
                                    return packets_[static_cast<std::size_t>(h.packet)].outcome != PacketOutcome::kPending;
                                  }),
                   in_flight_.end());
  active_.erase(std::remove_if(active_.begin(), active_.end(),
                               [&](int id) { return packets_[static_cast<std::size_t>(id)].outcome != PacketOutcome::kPending; }),
                active_.end());
}

}  // namespace tandem::network
