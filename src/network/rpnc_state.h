#pragma once

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/message.h"
#include "network/milp.h"
#include "network/topology.h"

// Everything R-PNC knows and remembers between steps, as plain data: one
// record per packet, the hops under way, and what the last solve planned.
// The scheduling algorithm is free functions over it (schedule.h,
// publish.h, traffic.h); RpncNetwork owns one and runs them in order.
namespace tandem::network {

enum class PacketOutcome { kPending, kDelivered, kSuperseded, kSkipped };
std::string PacketOutcomeName(PacketOutcome outcome);

// One packet, from its creation to its end (packets.csv, docs/outputs.md).
struct PacketRecord {
  int id{};
  int flow{};
  int origin{};
  int destination{};
  int sent_step{};
  std::optional<int> predicted_arrival_step;  // the first promise
  std::optional<int> current_promise_step;    // the promise now (later only after a failure or relaxation)
  std::optional<int> arrival_step;            // the step from which the receiver holds it
  // Under ReliabilitySplit::kPath: the arrival published at the sending step,
  // phi-reliable over the whole path (docs/method.md 1.6a).
  std::optional<int> path_deadline_step;
  PacketOutcome outcome{PacketOutcome::kPending};
  int failures{};     // hops whose every reserved attempt failed
  int relaxations{};  // promises that a worsened channel made impossible
  bool forced{false};
  bool pinned{false};
  int node{};                 // where it is now
  bool promise_active{true};  // false once the channel broke the promise
  Message payload;            // what the sender handed it; the receiver gets exactly this

  bool scheduled() const { return !pinned && !forced; }
  bool holds_active_promise() const { return promise_active && current_promise_step.has_value(); }
};

// One scheduled hop, for hops.csv.
struct HopRecord {
  int packet_id{};
  int link{};
  int start_step{};
  int reserved_steps{};
  int attempts{};
  std::optional<int> success_step;
  bool best_effort{false};
};

// A hop under way: its reservation holds until it succeeds or runs out.
struct InFlight {
  int packet{};
  int hop_record{};
  int link{};
  int start_step{};
  int reserved_steps{};
  int attempts{};
  bool best_effort{false};  // an unpromised single attempt on idle resources
  int end_step() const { return start_step + reserved_steps; }
};

// A hop the last solve planned for a promised packet: (link, absolute start
// step, repetitions).
struct PlannedHop {
  int link{};
  int start_step{};
  int reps{};
};

struct RpncStepStats {
  double solve_ms{};  // the MILP solver alone
  double plan_ms{};   // the whole planning step: packets, repetitions, MILP build and solve, promises, publishing
  MilpStatus status{MilpStatus::kOptimal};
  bool branch_and_bound{false};  // CBC searched; otherwise the LP relaxation was integral
  bool by_flow{false};           // solved flow by flow: no shared capacity bound (network/milp_blocks.h)
  int binaries{};
  int rows{};
};

struct RpncCounters {
  int consistency_deactivations{};  // promises broken by the realised channel
  int consistency_relaxations{};    // promises a worsened channel made impossible
  int solver_fallbacks{};           // steps without a schedule from the MILP
  int superseded{};                 // dropped: a newer packet of the flow was delivered first
  int skipped{};                    // dropped by the scheduler as stale before a promise
  int best_effort_hops{};           // single unpromised attempts on resources the plan left idle
  int capacity_violations{};        // checked every step; must stay 0
};

struct RpncState {
  // The packets not yet retired (RpncNetwork::Retire), by id from
  // first_packet_id on; without retiring, every packet ever created.
  std::deque<PacketRecord> packets;
  int first_packet_id{0};
  std::vector<int> active;  // ids of the packets still in the network
  std::vector<InFlight> in_flight;
  std::deque<HopRecord> hops;  // by index from first_hop on, as packets
  int first_hop{0};
  // Per flow: (step, sent step) each time the newest information its
  // receiver holds changed, oldest first; pruned as packets retire, never
  // below the newest change.
  std::vector<std::deque<std::pair<int, int>>> held_since;
  std::vector<DelayPrediction> predictions;  // per flow, published at the last step
  std::vector<RpncStepStats> step_stats;
  RpncCounters counters;
  // Planned arrivals (absolute steps) of the packets that flows will send in
  // the horizon, from the last solve: per flow, (sent step, arrival step).
  std::vector<std::vector<std::pair<int, int>>> planned_future;
  // The hops the last solve planned for each packet it promised, by (flow, sent step).
  std::map<std::pair<int, int>, std::vector<PlannedHop>> committed;

  explicit RpncState(std::size_t flows = 0) : held_since(flows), predictions(flows), planned_future(flows) {}

  PacketRecord& packet(int id) { return packets[static_cast<std::size_t>(id - first_packet_id)]; }
  const PacketRecord& packet(int id) const { return packets[static_cast<std::size_t>(id - first_packet_id)]; }
  HopRecord& hop(int index) { return hops[static_cast<std::size_t>(index - first_hop)]; }
  int next_packet_id() const { return first_packet_id + static_cast<int>(packets.size()); }
  int next_hop() const { return first_hop + static_cast<int>(hops.size()); }
  // The sending step of the newest information the flow's receiver held at
  // `step` (kInitialKnowledgeSentStep before any delivery).
  int held_at(int flow, int step) const;
  // The sending step of the newest information the flow's receiver holds:
  // the common initial knowledge before the first delivery.
  int held_sent_step(int flow) const { return newest_delivered(flow).value_or(kInitialKnowledgeSentStep); }
  // The sending step of the newest packet delivered on the flow; nothing before the first.
  std::optional<int> newest_delivered(int flow) const {
    const auto& changes = held_since[static_cast<std::size_t>(flow)];
    return changes.empty() ? std::nullopt : std::optional<int>(changes.back().second);
  }
  // Drops the ids of packets that are no longer pending from `active`.
  void ForgetFinished();
};

bool IsBaseStation(const Topology& topology, int node);

}  // namespace tandem::network
