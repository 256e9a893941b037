#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "network/rpnc.h"

namespace tandem::network {
namespace {

// Retiring records as the run goes (RpncNetwork::Retire) hands over every
// packet and hop once, in order, with the on-time verdict the whole run's
// records give (information at least as new by the first published promise,
// and by the schedule's), and keeps only a window of records in memory.
TEST(Rpnc, RetiringAsItGoesHandsOverEveryRecordWithTheWholeRunsVerdict) {
  constexpr int kSteps = 600;
  const std::vector<NodePosition> positions{{0, 0}, {-15, 0}, {-30, 0}, {100, 50}};
  RpncConfig config;
  config.chain = GilbertElliott(0.9, 0.4, 0.05, 0.2);
  config.flows = {{"v1->v2", 0, 1, 1, std::nullopt}, {"v2->v3", 1, 2, 1, std::nullopt}};
  config.phi = 0.95;
  config.reliability_split = ReliabilitySplit::kPath;
  const Topology topology = BuildCellular({"v1", "v2", "v3"}, {{"cn4", 2, 2}}, false);
  RpncNetwork whole(topology, config, 7);
  RpncNetwork retiring(topology, config, 7);
  std::vector<RetiredPacket> packets;
  std::vector<HopRecord> hops;
  std::size_t most_kept = 0;
  for (int k = 0; k < kSteps; ++k) {
    whole.Step(k, positions);
    retiring.Step(k, positions);
    Retired r = retiring.Retire(k);
    packets.insert(packets.end(), r.packets.begin(), r.packets.end());
    hops.insert(hops.end(), r.hops.begin(), r.hops.end());
    most_kept = std::max(most_kept, retiring.packets().size());
  }
  Retired rest = retiring.RetireAll();
  packets.insert(packets.end(), rest.packets.begin(), rest.packets.end());
  hops.insert(hops.end(), rest.hops.begin(), rest.hops.end());
  EXPECT_LT(most_kept, 60u) << "a window of records, not the run's";
  ASSERT_EQ(packets.size(), whole.packets().size());
  ASSERT_EQ(hops.size(), whole.hops().size());
  std::map<int, std::map<int, int>> arrivals;  // flow -> sent -> arrival, over the whole run
  for (const PacketRecord& p : whole.packets()) {
    if (p.arrival_step) arrivals[p.flow][p.sent_step] = *p.arrival_step;
  }
  auto met = [&](const PacketRecord& p, int deadline) {
    const auto& flow = arrivals[p.flow];
    for (auto it = flow.lower_bound(p.sent_step); it != flow.end(); ++it) {
      if (it->second <= deadline) return true;
    }
    return false;
  };
  int promised = 0, earlier = 0;
  for (std::size_t i = 0; i < packets.size(); ++i) {
    const PacketRecord& p = whole.packets()[i];
    const RetiredPacket& r = packets[i];
    ASSERT_EQ(r.record.id, p.id);
    EXPECT_EQ(r.record.arrival_step, p.arrival_step);
    EXPECT_EQ(r.record.outcome, p.outcome);
    ASSERT_EQ(r.on_time.has_value(), p.predicted_arrival_step.has_value()) << p.id;
    if (!p.predicted_arrival_step) continue;
    ++promised;
    const int schedule = *p.predicted_arrival_step;
    const int published = std::min(schedule, p.path_deadline_step.value_or(schedule));
    earlier += published < schedule ? 1 : 0;
    EXPECT_EQ(*r.on_time, met(p, published)) << p.id;
    EXPECT_EQ(*r.on_time_by_schedule, met(p, schedule)) << p.id;
  }
  EXPECT_GT(promised, 500);
  EXPECT_GT(earlier, 50) << "the two verdicts are tested apart";
  for (std::size_t i = 0; i < hops.size(); ++i) {
    EXPECT_EQ(hops[i].packet_id, whole.hops()[i].packet_id);
    EXPECT_EQ(hops[i].attempts, whole.hops()[i].attempts);
  }
}

}  // namespace
}  // namespace tandem::network
