#include "network/rpnc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <tuple>

#include "core/rng.h"

namespace tandem::network {
namespace {

// The paper's network: three vehicles and one base station; v1 -> v2
// scheduled, v2 -> v3 pinned to 1 step.
struct PaperNetwork {
  Topology topology = BuildCellular({"v1", "v2", "v3"}, {{"cn4", 1, 1}}, false);
  std::vector<NodePosition> positions{{0, 0}, {-15, 0}, {-30, 0}, {100, 50}};

  RpncConfig Config(Dtmc chain) const {
    RpncConfig config;
    config.chain = std::move(chain);
    config.horizon_steps = 10;
    config.flows = {{"v1->v2", 0, 1, 1, std::nullopt}, {"v2->v3", 1, 2, 1, 1}};
    return config;
  }
};

TEST(Topology, CellularBuilderMakesUplinksDownlinksAndGroups) {
  const Topology t = BuildCellular({"a", "b"}, {{"bs", 1, 2}}, true);
  ASSERT_EQ(t.nodes().size(), 3u);
  ASSERT_EQ(t.links().size(), 6u);  // 2 up, 2 down, 2 direct
  const Eigen::MatrixXi r = t.RoutingMatrix();
  for (Eigen::Index j = 0; j < r.cols(); ++j) {
    EXPECT_EQ(r.col(j).sum(), 0);
    EXPECT_EQ(r.col(j).cwiseAbs().sum(), 2);
  }
  const Eigen::MatrixXi c = t.ConstituencyMatrix();
  EXPECT_EQ(c.rows(), 6);  // a.tx, a.rx, b.tx, b.rx, bs.rx, bs.tx
  EXPECT_EQ(t.groups()[5].capacity, 2);
  // a sends on its uplink and its direct link to b; it receives on its
  // downlink and b's direct link.
  EXPECT_EQ(c.row(0).sum(), 2);
  EXPECT_EQ(c.row(1).sum(), 2);
  for (Eigen::Index j = 0; j < c.cols(); ++j) EXPECT_EQ(c.col(j).sum(), 2) << "every link occupies two groups";
}

// A packet carries a copy of the message its sender handed it: whatever
// the sender does with its own record afterwards, the receiver gets what
// left, on the step the packet arrives, and nothing that was not delivered.
TEST(Rpnc, APacketCarriesTheMessageItWasHandedWhateverTheSenderDoesLater) {
  PaperNetwork paper;
  RpncNetwork network(paper.topology, paper.Config(GilbertElliott(0.9, 0.3, 0.1, 0.3)), 5);
  std::map<std::pair<int, int>, double> handed;  // (flow, sent step) -> position it carried
  int deliveries = 0;
  for (int k = 0; k < 200; ++k) {
    network.Plan(k, paper.positions);
    std::vector<Message> outbox(2);
    for (int f = 0; f < 2; ++f) {
      outbox[static_cast<std::size_t>(f)] = {k, 1000.0 * f + k, 20.0, {0.1 * k}, {0.0}, std::nullopt};
      handed[{f, k}] = 1000.0 * f + k;
    }
    std::vector<Message> history = outbox;
    const std::vector<Delivery> delivered = network.Send(k, history);
    for (Message& m : history) {  // the sender rewrites its own record
      m.position_m = -1.0;
      m.plan.assign(1, 99.0);
    }
    for (const Delivery& d : delivered) {
      ++deliveries;
      EXPECT_EQ(d.arrival_step, k + 1);
      EXPECT_LE(d.payload.sent_step, k);
      EXPECT_EQ(d.payload.position_m, handed.at({d.flow, d.payload.sent_step}));
      EXPECT_DOUBLE_EQ(d.payload.plan.at(0), 0.1 * d.payload.sent_step);
      // The packet the network recorded as delivered then is this one.
      bool recorded = false;
      for (const PacketRecord& p : network.packets()) {
        recorded |= p.flow == d.flow && p.sent_step == d.payload.sent_step && p.arrival_step == k + 1;
      }
      EXPECT_TRUE(recorded) << "flow " << d.flow << " sent " << d.payload.sent_step;
    }
  }
  int recorded_deliveries = 0;
  for (const PacketRecord& p : network.packets()) recorded_deliveries += p.arrival_step ? 1 : 0;
  EXPECT_EQ(deliveries, recorded_deliveries);
  EXPECT_GT(deliveries, 250);
}

TEST(Rpnc, PerfectChannelDeliversEveryPacketInTwoSteps) {
  PaperNetwork paper;
  RpncNetwork network(paper.topology, paper.Config(IndependentChannel(1.0)), 1);
  for (int k = 0; k < 30; ++k) {
    network.Step(k, paper.positions);
    if (k >= 2) {
      EXPECT_EQ(network.predictions()[0].tau_steps, 2) << k;
      EXPECT_EQ(network.predictions()[0].age_steps[0], 2) << k;
      EXPECT_EQ(network.predictions()[1].tau_steps, 1) << k;
    }
  }
  for (const PacketRecord& p : network.packets()) {
    if (p.sent_step >= 28) continue;
    EXPECT_EQ(p.outcome, PacketOutcome::kDelivered) << p.id;
    EXPECT_EQ(*p.arrival_step - p.sent_step, p.flow == 0 ? 2 : 1);
    EXPECT_EQ(*p.arrival_step, *p.predicted_arrival_step);
  }
  EXPECT_EQ(network.counters().capacity_violations, 0);
}

TEST(Rpnc, ForcedDelaysHoldThePacketAndShowInTheAge) {
  PaperNetwork paper;
  RpncConfig config = paper.Config(IndependentChannel(1.0));
  for (int sent = 10; sent <= 13; ++sent) config.forced_delays.push_back({0, sent, 4});
  RpncNetwork network(paper.topology, config, 1);
  std::map<int, std::vector<int>> ages;
  for (int k = 0; k < 20; ++k) {
    network.Step(k, paper.positions);
    ages[k] = network.predictions()[0].age_steps;
  }
  // The paper's point: d_14^{2,1} = 4, the information sent at k = 10.
  // Packet 9 arrives at 11; 10..13 at 14..17; 14 at 16.
  EXPECT_EQ(ages[14][0], 4);
  EXPECT_EQ(ages[10][4], 4) << "known to the network when it plans at k = 10";
  EXPECT_EQ(network.predictions()[0].age_steps[0], 2);
}

// The cell of the reliability tests: two scheduled flows through a base
// station with room for two hops each way, so that most packets get a
// promise; phi 0.95, run for `steps`.
constexpr double kCellPhi = 0.95;
RpncNetwork RunReliabilityCell(ReliabilitySplit split, int steps) {
  const std::vector<NodePosition> positions{{0, 0}, {-15, 0}, {-30, 0}, {100, 50}};
  RpncConfig config;
  config.chain = GilbertElliott(0.9, 0.4, 0.05, 0.2);
  config.flows = {{"v1->v2", 0, 1, 1, std::nullopt}, {"v2->v3", 1, 2, 1, std::nullopt}};
  config.phi = kCellPhi;
  config.reliability_split = split;
  RpncNetwork network(BuildCellular({"v1", "v2", "v3"}, {{"cn4", 2, 2}}, false), config, 7);
  for (int k = 0; k < steps; ++k) network.Step(k, positions);
  return network;
}

// The packets promised to arrive before the run's last step, and how many
// kept `deadline_of` their promise: information at least as new as the
// packet's reached the destination by then (docs/method.md 1.5: only the
// newest information of a flow matters).
struct OnTimeCount {
  int promised{};
  int on_time{};
  double share() const { return static_cast<double>(on_time) / promised; }
};
OnTimeCount CountOnTime(const RpncNetwork& network, int steps,
                        const std::function<int(const PacketRecord&)>& deadline_of) {
  std::map<int, std::map<int, int>> arrivals;  // flow -> sent -> arrival
  for (const PacketRecord& p : network.packets()) {
    if (p.arrival_step) arrivals[p.flow][p.sent_step] = *p.arrival_step;
  }
  OnTimeCount count;
  for (const PacketRecord& p : network.packets()) {
    if (!p.predicted_arrival_step || *p.predicted_arrival_step >= steps - 1) continue;
    ++count.promised;
    const int deadline = deadline_of(p);
    const auto& flow = arrivals[p.flow];
    bool met = false;
    for (auto it = flow.lower_bound(p.sent_step); it != flow.end() && !met; ++it) met = it->second <= deadline;
    count.on_time += met ? 1 : 0;
  }
  return count;
}

// Three standard errors of the share of n packets below phi (one-sided,
// ~0.1 % false alarm).
double ThreeSigmaBelow(double phi, int n) { return phi - 3.0 * std::sqrt(phi * (1.0 - phi) / n); }

// Over many packets on a lossy channel, the share whose information arrives
// by its first promised step is at least phi, within three standard errors.
TEST(Rpnc, DeliversByThePromiseWithReliabilityPhi) {
  constexpr int kSteps = 14000;
  const RpncNetwork network = RunReliabilityCell(ReliabilitySplit::kPerHop, kSteps);
  const OnTimeCount count =
      CountOnTime(network, kSteps, [](const PacketRecord& p) { return *p.predicted_arrival_step; });
  EXPECT_GE(count.promised, 10000);
  EXPECT_GE(count.share(), ThreeSigmaBelow(kCellPhi, count.promised)) << count.on_time << " of " << count.promised;
  EXPECT_EQ(network.counters().capacity_violations, 0);
  int searched = 0;
  for (const auto& s : network.step_stats()) searched += s.branch_and_bound ? 1 : 0;
  std::printf(
      "on time %d of %d promised packets (%.4f, phi %.2f); deactivations %d, relaxations %d; "
      "branch and bound in %d of %d steps\n",
      count.on_time, count.promised, count.share(), kCellPhi, network.counters().consistency_deactivations,
      network.counters().consistency_relaxations, searched, kSteps);
}

// The path split (docs/method.md 1.6a): the deadline published for a packet
// through the base station is the step it reaches with probability phi over
// both hops, its retransmissions shared; it is met as often as phi asks, and
// it is earlier than the schedule's own promise for many packets.
TEST(Rpnc, PathDeadlinesAreMetWithReliabilityPhi) {
  constexpr int kSteps = 3000;
  const RpncNetwork network = RunReliabilityCell(ReliabilitySplit::kPath, kSteps);
  int earlier = 0;
  const OnTimeCount count = CountOnTime(network, kSteps, [&](const PacketRecord& p) {
    const int deadline = std::min(*p.predicted_arrival_step, p.path_deadline_step.value_or(*p.predicted_arrival_step));
    earlier += deadline < *p.predicted_arrival_step ? 1 : 0;
    return deadline;
  });
  ASSERT_GE(count.promised, 3000);
  EXPECT_GE(count.share(), ThreeSigmaBelow(kCellPhi, count.promised)) << count.on_time << " of " << count.promised;
  EXPECT_GT(earlier, count.promised / 5) << "the path deadline is earlier than the per-hop one for many packets";
  std::printf("path deadlines: on time %d of %d (%.4f, phi %.2f); earlier than the schedule's for %d\n", count.on_time,
              count.promised, count.share(), kCellPhi, earlier);
}

}  // namespace
}  // namespace tandem::network

namespace tandem::network {
namespace {

// Random cellular topologies and traffic. Checked from the published records
// alone: at no step do the hops active in a conflict group exceed its
// capacity, and every hop starts from the node where its packet is.
TEST(Rpnc, RandomNetworksRespectCapacityAndProcessability) {
  Rng rng = MakeRng(99, RngStream::kTest);
  for (int trial = 0; trial < 12; ++trial) {
    const int vehicles = 2 + static_cast<int>(rng.Uniform() * 5);
    const int stations = 1 + static_cast<int>(rng.Uniform() * 2);
    std::vector<std::string> ids;
    // Names built by appending: GCC 12 warns falsely (-Wrestrict) on "x" + to_string.
    for (int v = 0; v < vehicles; ++v) ids.push_back(std::string("v").append(std::to_string(v)));
    std::vector<BaseStationSpec> bs;
    for (int b = 0; b < stations; ++b) {
      bs.push_back({std::string("bs").append(std::to_string(b)), 1 + static_cast<int>(rng.Uniform() * 2), 1});
    }
    const Topology topology = BuildCellular(ids, bs, rng.Uniform() < 0.3);
    RpncConfig config;
    config.chain = GilbertElliott(0.7 + 0.3 * rng.Uniform(), 0.2 + 0.3 * rng.Uniform(), 0.1, 0.3);
    config.horizon_steps = 6 + static_cast<int>(rng.Uniform() * 6);
    for (int v = 1; v < vehicles; ++v) {
      config.flows.push_back({"f", v - 1, v, 1 + static_cast<int>(rng.Uniform() * 2), std::nullopt});
    }
    std::vector<NodePosition> positions;
    for (std::size_t n = 0; n < topology.nodes().size(); ++n)
      positions.push_back({rng.Uniform(0, 500), rng.Uniform(0, 50)});
    RpncNetwork network(topology, config, static_cast<std::uint64_t>(trial));
    constexpr int kSteps = 150;
    for (int k = 0; k < kSteps; ++k) network.Step(k, positions);

    // Occupancy: a hop holds its groups from its start for each attempt made.
    std::vector<std::vector<int>> load(topology.groups().size(), std::vector<int>(kSteps + 20, 0));
    for (const HopRecord& hop : network.hops()) {
      ASSERT_LE(hop.attempts, hop.reserved_steps);
      for (int g : topology.links()[static_cast<std::size_t>(hop.link)].groups) {
        for (int t = hop.start_step; t < hop.start_step + hop.attempts; ++t)
          ++load[static_cast<std::size_t>(g)][static_cast<std::size_t>(t)];
      }
    }
    for (std::size_t g = 0; g < load.size(); ++g) {
      for (int t = 0; t < kSteps; ++t) {
        ASSERT_LE(load[g][static_cast<std::size_t>(t)], topology.groups()[g].capacity)
            << "trial " << trial << ", group " << topology.groups()[g].id << ", step " << t;
      }
    }
    // Processability: replay each packet's hops in order.
    std::map<int, std::vector<const HopRecord*>> by_packet;
    for (const HopRecord& hop : network.hops()) by_packet[hop.packet_id].push_back(&hop);
    for (const auto& [packet_id, hops] : by_packet) {
      const PacketRecord& packet = network.packets()[static_cast<std::size_t>(packet_id)];
      int at = packet.origin;
      int free_from = packet.sent_step;
      for (const HopRecord* hop : hops) {
        const Link& link = topology.links()[static_cast<std::size_t>(hop->link)];
        ASSERT_EQ(link.from, at) << "packet " << packet_id << " hop from a node where it is not";
        ASSERT_GE(hop->start_step, free_from) << "packet " << packet_id << " in two hops at once";
        free_from = hop->start_step + hop->attempts;
        if (hop->success_step) at = link.to;
      }
    }
    EXPECT_EQ(network.counters().capacity_violations, 0);
  }
}

// A promised arrival never gets later unless that packet recorded a failure
// (its hop ran out of attempts) or a relaxation (a worsened channel made the
// promise impossible, counted).
TEST(Rpnc, PromisesNeverGetLaterWithoutARecordedFailure) {
  const Topology topology = BuildCellular({"v1", "v2", "v3"}, {{"cn4", 1, 1}}, false);
  const std::vector<NodePosition> positions{{0, 0}, {-15, 0}, {-30, 0}, {100, 50}};
  RpncConfig config;
  config.chain = GilbertElliott(0.9, 0.4, 0.1, 0.25);
  config.phi = 0.95;
  config.flows = {{"v1->v2", 0, 1, 1, std::nullopt}, {"v2->v3", 1, 2, 1, std::nullopt}};
  RpncNetwork network(topology, config, 3);
  // Per packet: its promise, and its failure and relaxation counts when that
  // promise was made.
  struct Promise {
    int step;
    int failures;
    int relaxations;
  };
  std::map<int, Promise> promises;
  int promises_checked = 0;
  int later_after_failure = 0;
  for (int k = 0; k < 3000; ++k) {
    network.Step(k, positions);
    for (const PacketRecord& p : network.packets()) {
      if (!p.current_promise_step) continue;
      const auto previous = promises.find(p.id);
      if (previous != promises.end()) {
        ++promises_checked;
        if (*p.current_promise_step > previous->second.step) {
          const bool excused = p.failures > previous->second.failures || p.relaxations > previous->second.relaxations;
          ASSERT_TRUE(excused) << "packet " << p.id << ": promise " << previous->second.step << " became "
                               << *p.current_promise_step << " at step " << k << " with no failure since";
          ++later_after_failure;
        }
      }
      if (previous == promises.end() || *p.current_promise_step != previous->second.step) {
        promises[p.id] = {*p.current_promise_step, p.failures, p.relaxations};
      }
    }
  }
  EXPECT_GT(later_after_failure, 0) << "some promises were broken and renewed";
  EXPECT_GT(promises_checked, 1000);
  EXPECT_GT(network.counters().consistency_deactivations, 0) << "the channel was lossy enough to break promises";
}

// A channel too bad for a reliable two-hop schedule within the horizon from
// a vehicle: best-effort attempts still deliver information (and a packet
// that reaches the base station by luck may then get a promise).
TEST(Rpnc, BestEffortDeliversWhenNothingCanBePromised) {
  PaperNetwork paper;
  RpncNetwork network(paper.topology, paper.Config(GilbertElliott(0.8, 0.3, 0.1, 0.2)), 4);
  for (int k = 0; k < 300; ++k) network.Step(k, paper.positions);
  int delivered = 0;
  for (const PacketRecord& p : network.packets()) {
    if (p.flow != 0) continue;
    delivered += p.arrival_step ? 1 : 0;
  }
  EXPECT_GT(delivered, 30);
  EXPECT_GT(network.counters().best_effort_hops, 100);
}

// Solving flow by flow (network/milp_blocks.h) gives the whole problem's
// schedule: on random cells, from a roomy one where every step goes flow by
// flow to a contended one where most steps fall back to the whole problem,
// the same hops, arrivals and published ages, step for step.
TEST(Rpnc, FlowByFlowGivesTheWholeProblemsSchedule) {
  Rng rng = MakeRng(7, RngStream::kTest);
  int by_flow_steps = 0;
  int whole_steps = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const int vehicles = 3 + static_cast<int>(rng.Uniform() * 6);
    std::vector<std::string> ids;
    for (int v = 0; v < vehicles; ++v) ids.push_back(std::string("v").append(std::to_string(v)));
    const int capacity = trial % 2 == 0 ? 2 * vehicles : 1 + static_cast<int>(rng.Uniform() * 2);
    const Topology topology = BuildCellular(ids, {{"bs", capacity, capacity}}, false);
    RpncConfig config;
    config.chain = GilbertElliott(0.9 + 0.1 * rng.Uniform(), 0.3 + 0.4 * rng.Uniform(), 0.05, 0.3);
    config.horizon_steps = 5 + static_cast<int>(rng.Uniform() * 8);
    for (int v = 1; v < vehicles; ++v) config.flows.push_back({"f", v - 1, v, 1, std::nullopt});
    std::vector<NodePosition> positions;
    for (std::size_t n = 0; n < topology.nodes().size(); ++n)
      positions.push_back({-15.0 * static_cast<double>(n), 0.0});
    RpncConfig whole_config = config;
    whole_config.solve_by_flow = false;
    RpncNetwork by_flow(topology, config, static_cast<std::uint64_t>(trial));
    RpncNetwork whole(topology, whole_config, static_cast<std::uint64_t>(trial));
    for (int k = 0; k < 80; ++k) {
      by_flow.Step(k, positions);
      whole.Step(k, positions);
      ASSERT_EQ(by_flow.predictions().size(), whole.predictions().size());
      for (std::size_t f = 0; f < whole.predictions().size(); ++f) {
        ASSERT_EQ(by_flow.predictions()[f].tau_steps, whole.predictions()[f].tau_steps)
            << "trial " << trial << ", k " << k;
        ASSERT_EQ(by_flow.predictions()[f].age_steps, whole.predictions()[f].age_steps)
            << "trial " << trial << ", k " << k;
      }
      (by_flow.step_stats().back().by_flow ? by_flow_steps : whole_steps) += 1;
    }
    ASSERT_EQ(by_flow.hops().size(), whole.hops().size()) << "trial " << trial;
    for (std::size_t h = 0; h < whole.hops().size(); ++h) {
      const HopRecord& a = by_flow.hops()[h];
      const HopRecord& b = whole.hops()[h];
      EXPECT_EQ(std::tie(a.packet_id, a.link, a.start_step, a.reserved_steps, a.attempts),
                std::tie(b.packet_id, b.link, b.start_step, b.reserved_steps, b.attempts))
          << "trial " << trial << ", hop " << h;
    }
    for (std::size_t p = 0; p < whole.packets().size(); ++p) {
      EXPECT_EQ(by_flow.packets()[p].arrival_step, whole.packets()[p].arrival_step)
          << "trial " << trial << ", packet " << p;
    }
  }
  EXPECT_GT(by_flow_steps, 200) << "the roomy cells go flow by flow";
  EXPECT_GT(whole_steps, 50) << "the contended cells fall back to the whole problem";
}

// Solves every MILP of a run with Clp's primal and with its own choice for
// the relaxation (MilpOptions::primal_above_columns), checks that they reach
// the same optimum, and hands on the default's answer.
struct BothRelaxations final : MilpSolver {
  struct Tally {
    int problems{0};
    int same_schedule{0};
  };
  explicit BothRelaxations(Tally& tally) : tally_(tally) {}

 private:
  MilpResult DoSolve(const MilpProblem& problem, const std::vector<double>& warm_start) const override {
    const MilpResult own = own_choice_->Solve(problem, warm_start);
    const MilpResult primal = primal_->Solve(problem, warm_start);
    EXPECT_EQ(own.status, primal.status);
    EXPECT_NEAR(primal.objective, own.objective, 1e-9 * std::max(1.0, std::abs(own.objective)));
    ++tally_.problems;
    if (primal.x == own.x) ++tally_.same_schedule;
    return own;
  }
  Tally& tally_;
  std::unique_ptr<MilpSolver> own_choice_ = MakeCbcSolver({1.0, 1 << 30});
  std::unique_ptr<MilpSolver> primal_ = MakeCbcSolver({1.0, 0});
};

TEST(Rpnc, ThePrimalAndTheDualRelaxationReachTheSameOptimum) {
  BothRelaxations::Tally tally;
  for (const int capacity : {1, 16}) {
    std::vector<std::string> ids;
    for (int v = 0; v < 8; ++v) ids.push_back(std::string("v").append(std::to_string(v)));
    RpncConfig config;
    config.chain = GilbertElliott(0.95, 0.4, 0.05, 0.3);
    config.solve_by_flow = false;
    for (int v = 1; v < 8; ++v) config.flows.push_back({"f", v - 1, v, 1, std::nullopt});
    const Topology topology = BuildCellular(ids, {{"bs", capacity, capacity}}, false);
    std::vector<NodePosition> positions;
    for (std::size_t n = 0; n < topology.nodes().size(); ++n)
      positions.push_back({-15.0 * static_cast<double>(n), 0.0});
    RpncNetwork network(topology, config, 3, std::make_unique<BothRelaxations>(tally));
    for (int k = 0; k < 60; ++k) network.Step(k, positions);
  }
  EXPECT_GE(tally.problems, 100);
  // Where the optimum is unique the schedules are the same; in a contended
  // cell many schedules tie, and the two may pick different ones (23 of
  // 120 problems here).
  EXPECT_GT(tally.same_schedule, tally.problems / 2);
}

TEST(Rpnc, SameSeedSameRecordsAndOtherSeedOtherLuck) {
  PaperNetwork paper;
  auto run = [&](std::uint64_t seed) {
    RpncNetwork network(paper.topology, paper.Config(GilbertElliott(0.9, 0.4, 0.1, 0.2)), seed);
    for (int k = 0; k < 300; ++k) network.Step(k, paper.positions);
    std::vector<std::optional<int>> arrivals;
    for (const PacketRecord& p : network.packets()) arrivals.push_back(p.arrival_step);
    return arrivals;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

}  // namespace
}  // namespace tandem::network
