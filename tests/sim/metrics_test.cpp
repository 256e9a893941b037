#include "sim/record/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tandem::sim {
namespace {

std::vector<Platoon> ThreeVehicles() {
  Platoon p;
  p.id = "p1";
  p.vehicles = {{"v1", 5, 100, 25}, {"v2", 5, 85, 25}, {"v3", 5, 70, 25}};
  return {p};
}

TEST(Metrics, CostIsTheWeightedSumOfSquaredDeviations) {
  CostWeights w;
  w.position = 2.0;
  w.speed = 0.5;
  w.input = 0.1;
  MetricsAccumulator acc(ThreeVehicles(), w, 0.3);
  acc.Add(0, {0.0, 0.0, 1.0, 1.0, std::nan("")});  // leader: only an input deviation
  acc.Add(1, {1.0, 2.0, 3.0, 3.0, 11.0});
  acc.Add(1, {-1.0, 0.0, 0.0, 0.0, 9.0});
  acc.Add(2, {2.0, 0.0, 0.0, 0.0, 12.0});
  const auto m = acc.Finish();
  ASSERT_EQ(m.size(), 3u);
  EXPECT_TRUE(m[0].is_leader);
  EXPECT_DOUBLE_EQ(m[0].state_cost, 0.0);
  EXPECT_DOUBLE_EQ(m[0].input_cost, 0.1);
  EXPECT_DOUBLE_EQ(m[1].state_cost, 2.0 * 1 + 0.5 * 4 + 2.0 * 1);
  EXPECT_DOUBLE_EQ(m[1].input_cost, 0.1 * 9);
  EXPECT_DOUBLE_EQ(m[1].cost, m[1].state_cost + m[1].input_cost);
  EXPECT_DOUBLE_EQ(m[1].min_gap_m, 9.0);
  EXPECT_DOUBLE_EQ(m[1].max_abs_spacing_error_m, 1.0);
  EXPECT_DOUBLE_EQ(m[1].rms_spacing_error_m, 1.0);
  EXPECT_DOUBLE_EQ(m[1].rms_jerk_mps3, 10.0);  // (0 - 3) / 0.3
  EXPECT_DOUBLE_EQ(m[2].spacing_error_amplification, 2.0);
  EXPECT_TRUE(std::isnan(m[1].spacing_error_amplification));  // the first follower has no follower ahead
}

}  // namespace
}  // namespace tandem::sim
