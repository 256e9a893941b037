#pragma once

#include <optional>
#include <string>
#include <vector>

#include "network/channel.h"
#include "network/dtmc.h"
#include "network/milp.h"

// What R-PNC is told before a run: its flows, its reliability target and
// horizon, the channel model it plans with, and its objective's weights
// (docs/method.md 1.5; the weights are Tandem's, docs/network.md).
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
// later; the network knows it when it plans (docs/method.md 2.5a).
struct ForcedDelayConfig {
  int flow{};
  int sent_step{};
  int delay_steps{};
};

// How phi is met over a path through a base station (docs/method.md 1.3 and
// 1.6a). Either way the schedule reserves sqrt(phi) on each of its hops.
enum class ReliabilitySplit {
  kPerHop,  // the paper's: a packet is promised by the end of its reserved hops
  kPath,    // Tandem's extension: promised by the step it reaches with probability phi over the whole path,
            // its retransmissions shared across both hops (network/path_arrival.h); never later than kPerHop
};

struct RpncConfig {
  double phi{0.99};
  ReliabilitySplit reliability_split{ReliabilitySplit::kPerHop};
  // If set, R-PNC also publishes the likely delay of each packet: the step
  // by which it arrives with this probability over its path
  // (DelayPrediction::likely_tau_steps, docs/method.md 1.6a).
  std::optional<double> likely_quantile;
  int horizon_steps{10};
  int tau_bar_steps{4};
  Dtmc chain;
  PathLoss path_loss;
  std::vector<FlowConfig> flows;
  std::vector<ForcedDelayConfig> forced_delays;
  MilpOptions milp;
  // Objective weights (docs/method.md 1.5): a packet costs 1 per step until it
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
  // Solve the MILP flow by flow first, and whole only where the flows
  // contend (network/milp_blocks.h); false always solves it whole.
  bool solve_by_flow{true};
  // Where flows solved alone contend: false solves the whole MILP; true
  // merges only the flows that broke a shared row and solves those again,
  // so that a corridor solves each contended cell alone (docs/method.md 1.7).
  bool merge_contended_flows{false};
  // Threads the flows' blocks are solved on; the schedule does not depend on it.
  int solve_threads{1};

  // Whether the packet that `flow` sends at `sent_step` has a forced delay.
  const ForcedDelayConfig* ForcedDelayOf(int flow, int sent_step) const;
};

struct NodePosition {
  double x_m{};
  double y_m{};
};

}  // namespace tandem::network
