#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "network/channel.h"
#include "network/milp.h"
#include "network/topology.h"

// Reliable Predictive Network Control (method.md 1.5 and 1.6): the
// receding-horizon MILP schedule of the cell, its reliable delay
// predictions, and the true transmissions.
namespace tandem::network {

struct FlowConfig {
  std::string name;  // "from->to"
  int origin{};      // node indices in the topology
  int destination{};
  int period_steps{1};
  // A pinned flow bypasses the scheduled cell: every packet arrives exactly
  // this many steps after it is sent (the paper's tau^{2,3} = 1).
  std::optional<int> fixed_delay_steps;
};

// The packet that `flow` sends at `sent_step` arrives exactly `delay_steps`
// later; the network knows it when it plans (method.md 2.5a).
struct ForcedDelayConfig {
  int flow{};
  int sent_step{};
  int delay_steps{};
};

struct RpncConfig {
  double phi{0.99};
  int horizon_steps{10};
  int tau_bar_steps{4};
  Dtmc chain;
  PathLoss path_loss;
  std::vector<FlowConfig> flows;
  std::vector<ForcedDelayConfig> forced_delays;
  MilpOptions milp;
  // Objective weights (method.md 1.5): a packet costs 1 per step until it
  // arrives (H + 1 if not within the horizon), times 1 + freshness_weight per
  // step of its sending time, so fresh packets win ties; every reserved hop
  // step costs hop_step_cost, so no resource is reserved for nothing.
  // Each packet's weight also grows with its flow's staleness (below).
  double freshness_weight{0.01};
  // ... and by staleness_weight per step of its flow's current information
  // age at the receiver (capped at 2 H), so that no flow starves while others
  // that share a radio or a cell get through.
  double staleness_weight{0.2};
  double hop_step_cost{0.01};
  double consistency_penalty{1000.0};
  // Unpromised packets kept per flow, newest first; older ones are skipped.
  int max_unpromised_per_flow{2};
};

struct NodePosition {
  double x_m{};
  double y_m{};
};

enum class PacketOutcome { kPending, kDelivered, kSuperseded, kSkipped };
std::string PacketOutcomeName(PacketOutcome outcome);

// One packet's life, for packets.csv (docs/outputs.md).
struct PacketRecord {
  int id{};
  int flow{};
  int origin{};
  int destination{};
  int sent_step{};
  std::optional<int> predicted_arrival_step;  // the first promise
  std::optional<int> current_promise_step;    // the promise now (later only after a failure or relaxation)
  std::optional<int> arrival_step;            // the step from which the receiver holds it
  PacketOutcome outcome{PacketOutcome::kPending};
  int failures{};      // hops whose every reserved attempt failed
  int relaxations{};   // promises that a worsened channel made impossible
  bool forced{false};
  bool pinned{false};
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

// What the network tells the controllers at step k (method.md 1.6).
struct FlowPrediction {
  // tau_k: the predicted delay of the packet the origin sends at k; nothing
  // if it is not planned to arrive within the horizon.
  std::optional<int> tau_steps;
  // d_{k+l}, l = 0..H_net-1: the predicted age of the newest information of
  // the origin that the destination holds at step k + l.
  std::vector<int> age_steps;
};

struct RpncStepStats {
  double solve_ms{};
  MilpStatus status{MilpStatus::kOptimal};
  bool branch_and_bound{false};  // CBC searched; otherwise the LP relaxation was integral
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

class RpncNetwork {
 public:
  RpncNetwork(Topology topology, RpncConfig config, std::uint64_t seed,
              std::unique_ptr<MilpSolver> solver = MakeCbcSolver());

  // Step k, for k = 0, 1, 2, ... in order: creates the packets sent at k,
  // schedules, publishes the predictions, transmits, and delivers. Positions
  // are the nodes' at k, in topology order; they set each link's distance.
  void Step(int k, const std::vector<NodePosition>& positions);

  const Topology& topology() const { return topology_; }
  const RpncConfig& config() const { return config_; }
  // Published at the last Step, one per flow.
  const std::vector<FlowPrediction>& predictions() const { return predictions_; }
  // The sending step of the newest packet of `flow` that its destination
  // holds from step k + 1 on; nothing before the first delivery.
  std::optional<int> NewestDeliveredSentStep(int flow) const;
  const std::vector<PacketRecord>& packets() const { return packets_; }
  const std::vector<HopRecord>& hops() const { return hops_; }
  const std::vector<RpncStepStats>& step_stats() const { return step_stats_; }
  const RpncCounters& counters() const { return counters_; }

 private:
  struct InFlight {
    int packet{};
    int hop_record{};
    int link{};
    int start_step{};
    int reserved_steps{};
    int attempts{};
    bool best_effort{false};  // an unpromised single attempt on idle resources
  };
  struct PacketState {
    int node{};
    bool promise_active{true};  // false once the channel broke the promise
  };

  struct PlanPacket;
  struct HopVariable;
  struct ScheduleMilp;

  void CreatePackets(int k);
  std::vector<std::vector<int>> RepetitionTable(const std::vector<NodePosition>& positions) const;
  // One solve: the packets it plans, the groups already reserved, the MILP,
  // then promises and hops from its solution, then the predictions.
  void Schedule(int k, const std::vector<std::vector<int>>& repetitions);
  std::vector<PlanPacket> CollectPlan(int k) const;
  std::vector<std::vector<int>> Occupancy(int k) const;
  ScheduleMilp BuildMilp(int k, const std::vector<std::vector<int>>& repetitions, const std::vector<PlanPacket>& plan,
                         const std::vector<std::vector<int>>& occupied) const;
  void Publish(int k);
  void Transmit(int k, const std::vector<NodePosition>& positions);
  void DropObsolete();
  void CheckCapacity(int k);
  void StartBestEffortHops(int k);
  double SuccessFactor(int link, const std::vector<NodePosition>& positions) const;

  Topology topology_;
  RpncConfig config_;
  ChannelRealisation channel_;
  std::unique_ptr<MilpSolver> solver_;
  std::vector<PacketRecord> packets_;
  std::vector<PacketState> states_;
  std::vector<int> active_;  // packets still in the network
  std::vector<InFlight> in_flight_;
  std::vector<HopRecord> hops_;
  std::vector<FlowPrediction> predictions_;
  std::vector<std::optional<int>> newest_delivered_;  // per flow
  std::vector<RpncStepStats> step_stats_;
  RpncCounters counters_;
  // Planned arrivals (absolute steps) of the packets that flows will send in
  // the horizon, from the last solve: per flow, (sent step, arrival step).
  std::vector<std::vector<std::pair<int, int>>> planned_future_;
  // The hops the last solve planned for each packet that it promised, keyed
  // by (flow, sent step): (link, absolute start step, repetitions).
  struct PlannedHop {
    int link{};
    int start_step{};
    int reps{};
  };
  std::map<std::pair<int, int>, std::vector<PlannedHop>> committed_;
};

}  // namespace tandem::network
