#include "network/milp.h"
#include "network/milp_blocks.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>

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

// Two blocks, {a, b} and {c, d}, each choosing one of its columns (a, c
// cheaper), and a shared row a + c <= capacity. Room for both: the blocks'
// optimum stands. Room for one: it breaks the shared row, and the whole
// problem decides (b instead of a: the cheaper switch).
MilpProblem TwoBlocks(double capacity) {
  MilpProblem p;
  const int a = p.AddColumn(-3.0, 0.0, 1.0, true);
  const int b = p.AddColumn(-1.0, 0.0, 1.0, true);
  const int c = p.AddColumn(-5.0, 0.0, 1.0, true);
  const int d = p.AddColumn(-2.0, 0.0, 1.0, true);
  for (const auto& [x, y] : {std::pair{a, b}, std::pair{c, d}}) {
    const int one = p.AddRow(-kMilpInfinity, 1.0);
    p.Add(one, x, 1.0);
    p.Add(one, y, 1.0);
  }
  const int shared = p.AddRow(-kMilpInfinity, capacity);
  p.Add(shared, a, 1.0);
  p.Add(shared, c, 1.0);
  return p;
}

TEST(MilpBlocks, TheBlocksOptimumStandsWhereTheSharedRowsHold) {
  const auto solver = MakeCbcSolver();
  const BlockSolve roomy = SolveByBlocks(TwoBlocks(2.0), {0, 0, 1, 1}, *solver);
  EXPECT_TRUE(roomy.by_blocks);
  EXPECT_EQ(roomy.blocks, 2);
  ASSERT_EQ(roomy.result.status, MilpStatus::kOptimal);
  EXPECT_NEAR(roomy.result.objective, -8.0, 1e-9);
  EXPECT_EQ(roomy.result.x, (std::vector<double>{1, 0, 1, 0}));
  EXPECT_NEAR(roomy.result.objective, solver->Solve(TwoBlocks(2.0)).objective, 1e-9);
}

TEST(MilpBlocks, ASharedRowTheBlocksBreakSendsTheWholeProblemToTheSolver) {
  const auto solver = MakeCbcSolver();
  const BlockSolve tight = SolveByBlocks(TwoBlocks(1.0), {0, 0, 1, 1}, *solver);
  EXPECT_FALSE(tight.by_blocks);
  ASSERT_EQ(tight.result.status, MilpStatus::kOptimal);
  EXPECT_NEAR(tight.result.objective, -6.0, 1e-9);
  EXPECT_EQ(tight.result.x, (std::vector<double>{0, 1, 1, 0}));
}

// In a corridor (Contention::kMergeBlocks) only the blocks that break a
// shared row are merged and solved again: {a, b} and {c, d} contend, {e, f}
// does not and keeps its own solve. The result is the whole problem's
// optimum, the same on two threads as on one.
TEST(MilpBlocks, MergingSolvesOnlyTheContendingBlocksTogether) {
  MilpProblem p = TwoBlocks(1.0);
  const int e = p.AddColumn(-4.0, 0.0, 1.0, true);
  const int f = p.AddColumn(-1.5, 0.0, 1.0, true);
  const int own = p.AddRow(-kMilpInfinity, 1.0);
  p.Add(own, e, 1.0);
  p.Add(own, f, 1.0);
  const auto solver = MakeCbcSolver();
  const BlockSolve merged = SolveByBlocks(p, {0, 0, 1, 1, 2, 2}, *solver, Contention::kMergeBlocks);
  EXPECT_TRUE(merged.by_blocks);
  EXPECT_EQ(merged.blocks, 3);
  EXPECT_EQ(merged.merged_blocks, 2) << "{a, b} with {c, d}, and {e, f} alone";
  ASSERT_EQ(merged.result.status, MilpStatus::kOptimal);
  EXPECT_NEAR(merged.result.objective, solver->Solve(p).objective, 1e-9);
  EXPECT_EQ(merged.result.x, (std::vector<double>{0, 1, 1, 0, 1, 0}));
  const BlockSolve threaded = SolveByBlocks(p, {0, 0, 1, 1, 2, 2}, *solver, Contention::kMergeBlocks, 2);
  EXPECT_EQ(threaded.result.x, merged.result.x);
  // The paper's cell solves the whole problem instead.
  EXPECT_FALSE(SolveByBlocks(p, {0, 0, 1, 1, 2, 2}, *solver).by_blocks);
}

TEST(MilpBlocks, RejectsAColumnWithoutABlock) {
  const auto solver = MakeCbcSolver();
  EXPECT_THROW(SolveByBlocks(TwoBlocks(1.0), {0, 0, 1}, *solver), std::invalid_argument);
  EXPECT_THROW(SolveByBlocks(TwoBlocks(1.0), {0, 0, 1, -1}, *solver), std::invalid_argument);
}

}  // namespace
}  // namespace tandem::network
