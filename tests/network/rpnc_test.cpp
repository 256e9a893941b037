#include "network/rpnc.h"

#include <gtest/gtest.h>

#include <map>

#include "core/rng.h"
#include "network/time_graph.h"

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
  EXPECT_EQ(c.rows(), 4);  // a.radio, b.radio, bs.rx, bs.tx
  EXPECT_EQ(t.groups()[3].capacity, 2);
  // Every link uses each end's vehicle radio.
  EXPECT_EQ(c.row(0).sum(), 4);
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

// Over many packets on a lossy channel, the share whose information arrives
// by its first promised step is at least phi. Tolerance: with n promised
// packets the standard error of the share is sqrt(phi (1 - phi) / n); we
// allow three of them below phi (one-sided, ~0.1 % false alarm).
TEST(Rpnc, DeliversByThePromiseWithReliabilityPhi) {
  // Two scheduled flows through a base station with room for two hops each
  // way, so that most packets get a promise.
  const Topology topology = BuildCellular({"v1", "v2", "v3"}, {{"cn4", 2, 2}}, false);
  const std::vector<NodePosition> positions{{0, 0}, {-15, 0}, {-30, 0}, {100, 50}};
  RpncConfig config;
  config.chain = GilbertElliott(0.9, 0.4, 0.05, 0.2);
  config.flows = {{"v1->v2", 0, 1, 1, std::nullopt}, {"v2->v3", 1, 2, 1, std::nullopt}};
  config.phi = 0.95;
  RpncNetwork network(topology, config, 7);
  constexpr int kSteps = 14000;
  for (int k = 0; k < kSteps; ++k) network.Step(k, positions);

  // A promise is met when information at least as new as the packet's
  // reaches the destination by the promised step (method.md 1.5: only the
  // newest information of a flow matters).
  std::map<int, std::map<int, int>> first_arrival_of_newer;  // flow -> sent -> arrival
  for (const PacketRecord& p : network.packets()) {
    if (p.arrival_step) first_arrival_of_newer[p.flow][p.sent_step] = *p.arrival_step;
  }
  int promised = 0;
  int on_time = 0;
  for (const PacketRecord& p : network.packets()) {
    if (!p.predicted_arrival_step || *p.predicted_arrival_step >= kSteps - 1) continue;
    ++promised;
    const auto& arrivals = first_arrival_of_newer[p.flow];
    bool met = false;
    for (auto it = arrivals.lower_bound(p.sent_step); it != arrivals.end() && !met; ++it) {
      met = it->second <= *p.predicted_arrival_step;
    }
    on_time += met ? 1 : 0;
  }
  EXPECT_GE(promised, 10000);
  const double share = static_cast<double>(on_time) / promised;
  const double tolerance = 3.0 * std::sqrt(config.phi * (1.0 - config.phi) / promised);
  EXPECT_GE(share, config.phi - tolerance) << on_time << " of " << promised;
  EXPECT_EQ(network.counters().capacity_violations, 0);
  int searched = 0;
  for (const auto& s : network.step_stats()) searched += s.branch_and_bound ? 1 : 0;
  std::printf("on time %d of %d promised packets (%.4f, phi %.2f); deactivations %d, relaxations %d; "
              "branch and bound in %d of %d steps\n",
              on_time, promised, share, config.phi, network.counters().consistency_deactivations,
              network.counters().consistency_relaxations, searched, kSteps);
}

}  // namespace
}  // namespace tandem::network
