#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "core/message.h"
#include "network/channel.h"
#include "network/milp.h"
#include "network/path_arrival.h"
#include "network/rpnc_config.h"
#include "network/rpnc_state.h"
#include "network/schedule.h"
#include "network/topology.h"

// Reliable Predictive Network Control (docs/method.md 1.5 and 1.6): the
// receding-horizon MILP schedule of the cell, its reliable delay
// predictions, and the true transmissions of packets that carry messages.
namespace tandem::network {

// A packet that reached its receiver: it holds `payload` from arrival_step on.
struct Delivery {
  int flow{};
  int receiver{};  // node index
  int arrival_step{};
  Message payload;
};

// A packet whose record can no longer change, with whether information at
// least as new reached its receiver by the first promise it was published
// with (the path deadline where one was, docs/method.md 1.6a) and by the
// schedule's own (1.5); nothing for a packet never promised.
struct RetiredPacket {
  PacketRecord record;
  std::optional<bool> on_time;
  std::optional<bool> on_time_by_schedule;
};

// What Retire hands over: packets in id order, hops in the order they started.
struct Retired {
  std::vector<RetiredPacket> packets;
  std::vector<HopRecord> hops;
};

// Which links exist at each relative step of the horizon, [link][t]: a
// vehicle's radio links to cells other than its serving one do not, nor
// any of its radio links while a handover interrupts it (docs/method.md
// 1.7). Empty: every link at every step.
using LinkAvailability = std::vector<std::vector<bool>>;

class RpncNetwork {
 public:
  RpncNetwork(Topology topology, RpncConfig config, std::uint64_t seed,
              std::unique_ptr<MilpSolver> solver = MakeCbcSolver());

  // The first half of step k, for k = 0, 1, 2, ... in order: creates the
  // packets that the flows send at k, schedules them and publishes the
  // predictions. Positions are the nodes' at k, in topology order; they set
  // each link's distance for this step. `availability` is the topology
  // over the horizon: a hop is planned only where its link exists for all
  // its repetitions, and an attempt on a link that does not exist now fails.
  void Plan(int k, const std::vector<NodePosition>& positions, LinkAvailability availability = {});
  // The second half of step k: each flow's sender hands its message of step
  // k to the packet it sends now (outbox[f] for flow f; an empty outbox
  // sends empty messages), then the hops of k make their attempts. Returns
  // the packets delivered; their receivers hold them from step k + 1.
  std::vector<Delivery> Send(int k, const std::vector<Message>& outbox);
  // Both halves, with empty messages: the network alone (tandem network).
  void Step(int k, const std::vector<NodePosition>& positions);
  // After Send(k): hands over and forgets the oldest packets that are done
  // and whose promise has passed (so that whether they were on time is
  // known), and the hops older than every hop under way; memory then stays
  // flat with the run's length. Without it every record is kept.
  Retired Retire(int k);
  // Everything left, at the end of a run.
  Retired RetireAll();
  // What RetireAll would hand over now, without forgetting it.
  std::vector<RetiredPacket> Unretired() const;

  const Topology& topology() const { return topology_; }
  const RpncConfig& config() const { return config_; }
  // Published at the last Plan, one per flow.
  const std::vector<DelayPrediction>& predictions() const { return state_.predictions; }
  // The records not yet retired (all of them, where Retire is never called).
  const std::deque<PacketRecord>& packets() const { return state_.packets; }
  const std::deque<HopRecord>& hops() const { return state_.hops; }
  const std::vector<RpncStepStats>& step_stats() const { return state_.step_stats; }
  const RpncCounters& counters() const { return state_.counters; }

 private:
  // Each link's chain, with this step's path loss, and its state now.
  std::vector<LinkForecast> Forecasts() const;
  RepetitionTable ComputeRepetitions(const std::vector<LinkForecast>& forecasts) const;
  void Schedule(int k, const RepetitionTable& reps, const std::vector<LinkForecast>& forecasts);
  std::vector<Delivery> Transmit(int k);
  double SuccessFactor(int link) const;
  bool AvailableNow(int link) const;
  RetiredPacket Judged(const PacketRecord& record) const;
  Retired Take(std::size_t packets, std::size_t hops);

  Topology topology_;
  RpncConfig config_;
  ChannelRealisation channel_;
  std::unique_ptr<MilpSolver> solver_;
  // Flow by flow after a contended step: the next step to try, and the wait.
  static constexpr int kMaxByFlowBackoff = 32;
  int by_flow_retry_step_{0};
  int by_flow_backoff_{1};
  RpncState state_;
  std::vector<NodePosition> positions_;  // the nodes' positions at the step under way
  LinkAvailability availability_;        // the topology ahead, from the step under way
  int planned_step_{-1};                 // the step whose Plan ran last; Send must follow it
};

}  // namespace tandem::network
