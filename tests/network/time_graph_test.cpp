#include "network/time_graph.h"

#include <gtest/gtest.h>

#include "core/rng.h"

namespace tandem::network {
namespace {

// The paper's Fig. 2 (docs/method.md 1.4): CN1 -> CN2 weighs 2, 2, 1, ...;
// CN2 -> CN3 3, 1, 1, ...; CN1 -> CN3 4, 3, 2, .... From step 0 the best
// path is CN1 -> CN2 -> CN3, with delay 3.
TEST(EarliestArrival, PaperFigure2GivesDelayThreeViaCn2) {
  enum { kCn1, kCn2, kCn3 };
  const std::vector<TimeVaryingEdge> edges = {
      {kCn1, kCn2, {2, 2, 1, 1, 1, 1, 1, 1}},
      {kCn2, kCn3, {3, 1, 1, 1, 1, 1, 1, 1}},
      {kCn1, kCn3, {4, 3, 2, 2, 2, 2, 2, 2}},
  };
  const auto best = FindEarliestArrival(3, edges, kCn1, kCn3, 0, 10);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->arrival_step, 3);
  EXPECT_EQ(best->nodes, (std::vector<int>{kCn1, kCn2, kCn3}));
  EXPECT_EQ(best->start_steps, (std::vector<int>{0, 2}));
}

TEST(EarliestArrival, WaitingCanBeatLeavingNow) {
  // Leaving at 0 takes 5; waiting one step and leaving at 1 takes 1.
  const std::vector<TimeVaryingEdge> edges = {{0, 1, {5, 1, 1}}};
  const auto best = FindEarliestArrival(2, edges, 0, 1, 0, 10);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(best->arrival_step, 2);
  EXPECT_EQ(best->start_steps, (std::vector<int>{1}));
}

TEST(EarliestArrival, NothingWhenTheTargetIsOutOfReachWithinTheHorizon) {
  const std::vector<TimeVaryingEdge> edges = {{0, 1, {0, 0, 9}}};  // unusable, then too slow
  EXPECT_FALSE(FindEarliestArrival(2, edges, 0, 1, 0, 8).has_value());
}

// On random graphs the answer is never later than any single hop sequence
// that a brute-force enumeration of two-hop paths finds.
TEST(EarliestArrival, IsNoLaterThanAnyTwoHopPathOnRandomGraphs) {
  Rng rng = MakeRng(17, RngStream::kTest);
  for (int trial = 0; trial < 200; ++trial) {
    constexpr int kNodes = 5;
    constexpr int kHorizon = 12;
    std::vector<TimeVaryingEdge> edges;
    for (int a = 0; a < kNodes; ++a) {
      for (int b = 0; b < kNodes; ++b) {
        if (a == b || rng.Uniform() < 0.4) continue;
        TimeVaryingEdge e{a, b, {}};
        for (int t = 0; t < kHorizon; ++t) e.weights.push_back(1 + static_cast<int>(rng.Uniform() * 4));
        edges.push_back(e);
      }
    }
    const auto best = FindEarliestArrival(kNodes, edges, 0, 4, 0, kHorizon);
    for (const auto& first : edges) {
      if (first.from != 0) continue;
      for (int t0 = 0; t0 < kHorizon; ++t0) {
        const int mid = t0 + first.weights[static_cast<std::size_t>(t0)];
        if (first.to == 4 && mid <= kHorizon) {
          ASSERT_TRUE(best.has_value());
          EXPECT_LE(best->arrival_step, mid);
        }
        for (const auto& second : edges) {
          if (second.from != first.to || second.to != 4) continue;
          for (int t1 = mid; t1 < kHorizon; ++t1) {
            const int end = t1 + second.weights[static_cast<std::size_t>(t1)];
            if (end > kHorizon) continue;
            ASSERT_TRUE(best.has_value());
            EXPECT_LE(best->arrival_step, end);
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace tandem::network
