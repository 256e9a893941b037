#include "network/milp.h"

#include <gtest/gtest.h>

namespace tandem::network {
namespace {

// max 5a + 4b + 3c  s.t. 2a + 3b + c <= 5, 4a + b + 2c <= 11, 3a + 4b + 2c <= 8,
// binary a, b, c. Its LP relaxation is fractional, so CBC must branch;
// the optimum is a = 1, b = 0, c = 1 with value 8.
TEST(CbcSolver, SolvesAKnapsackWhoseRelaxationIsFractional) {
  MilpProblem p;
  const int a = p.AddColumn(-5.0, 0.0, 1.0, true);
  const int b = p.AddColumn(-4.0, 0.0, 1.0, true);
  const int c = p.AddColumn(-3.0, 0.0, 1.0, true);
  const double rows[3][4] = {{2, 3, 1, 5}, {4, 1, 2, 11}, {3, 4, 2, 8}};
  for (const auto& r : rows) {
    const int row = p.AddRow(-kMilpInfinity, r[3]);
    p.Add(row, a, r[0]);
    p.Add(row, b, r[1]);
    p.Add(row, c, r[2]);
  }
  // A cut that keeps {a, b} from both being 1 with c, making the LP fractional.
  const int tight = p.AddRow(-kMilpInfinity, 1.5);
  p.Add(tight, a, 1.0);
  p.Add(tight, b, 1.0);
  const MilpResult result = MakeCbcSolver()->Solve(p);
  ASSERT_EQ(result.status, MilpStatus::kOptimal);
  EXPECT_FALSE(result.by_relaxation) << "the relaxation is fractional: CBC had to search";
  EXPECT_NEAR(result.objective, -8.0, 1e-9);
  EXPECT_NEAR(result.x[static_cast<std::size_t>(a)], 1.0, 1e-9);
  EXPECT_NEAR(result.x[static_cast<std::size_t>(b)], 0.0, 1e-9);
  EXPECT_NEAR(result.x[static_cast<std::size_t>(c)], 1.0, 1e-9);
}

TEST(CbcSolver, AnIntegralRelaxationNeedsNoSearch) {
  MilpProblem p;
  const int x = p.AddColumn(-1.0, 0.0, 1.0, true);
  const int y = p.AddColumn(-1.0, 0.0, 1.0, true);
  const int row = p.AddRow(-kMilpInfinity, 1.0);
  p.Add(row, x, 1.0);
  p.Add(row, y, 1.0);
  const MilpResult result = MakeCbcSolver()->Solve(p);
  ASSERT_EQ(result.status, MilpStatus::kOptimal);
  EXPECT_TRUE(result.by_relaxation);
  EXPECT_NEAR(result.objective, -1.0, 1e-9);
}

TEST(CbcSolver, ReportsInfeasibility) {
  MilpProblem p;
  const int x = p.AddColumn(1.0, 0.0, 1.0, true);
  const int row = p.AddRow(2.0, kMilpInfinity);
  p.Add(row, x, 1.0);
  EXPECT_EQ(MakeCbcSolver()->Solve(p).status, MilpStatus::kInfeasible);
}

TEST(CbcSolver, RejectsAMalformedProblem) {
  MilpProblem p;
  p.AddColumn(1.0, 0.0, 1.0, true);
  p.Add(3, 0, 1.0);  // no row 3
  EXPECT_THROW(MakeCbcSolver()->Solve(p), std::invalid_argument);
}

}  // namespace
}  // namespace tandem::network
