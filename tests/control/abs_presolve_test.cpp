// The dense backend's presolve (control/qp/abs_presolve.h): which
// auxiliaries it takes out, what their rows become, and that the dense
// solver's answer through it is the whole problem's (Clp on the whole one).
#include "control/qp/abs_presolve.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control/qp/qp_solver.h"

namespace tandem::control {
namespace {

using qp_detail::AbsScope;
using qp_detail::EliminateAbsoluteValues;

// min (x0 - 3)^2 + (x1 + 1)^2 s.t. w >= |x0 - x1 - 1| (two rows), a >= |x1|
// (two rows), x0 + 2 w <= 4 and a <= 0.5 + x0 (a tightened row each). The
// auxiliaries w and a have no cost and no curvature.
QpProblem TwoAbsoluteValues() {
  QpProblem p;
  const int x0 = p.AddVariable(-6.0, -kQpInfinity, kQpInfinity);
  const int x1 = p.AddVariable(2.0, -kQpInfinity, kQpInfinity);
  p.AddHessian(x0, x0, 2.0);
  p.AddHessian(x1, x1, 2.0);
  const int w = p.AddVariable(0.0, 0.0, kQpInfinity);
  const int a = p.AddVariable(0.0, 0.0, kQpInfinity);
  for (const double sign : {1.0, -1.0}) {  // w >= +/-(x0 - x1 - 1)
    const int r = p.AddRow(-sign, kQpInfinity);
    p.AddConstraint(r, w, 1.0);
    p.AddConstraint(r, x0, -sign);
    p.AddConstraint(r, x1, sign);
  }
  for (const double sign : {1.0, -1.0}) {  // a >= +/- x1
    const int r = p.AddRow(0.0, kQpInfinity);
    p.AddConstraint(r, a, 1.0);
    p.AddConstraint(r, x1, -sign);
  }
  const int budget = p.AddRow(-kQpInfinity, 4.0);
  p.AddConstraint(budget, x0, 1.0);
  p.AddConstraint(budget, w, 2.0);
  const int cap = p.AddRow(-0.5, kQpInfinity);  // x0 - a >= -0.5
  p.AddConstraint(cap, x0, 1.0);
  p.AddConstraint(cap, a, -1.0);
  return p;
}

TEST(AbsPresolve, TakesOutEveryAuxiliaryThatOnlyStandsForAnAbsoluteValue) {
  const auto presolved = EliminateAbsoluteValues(TwoAbsoluteValues());
  EXPECT_EQ(presolved.reduced.variables(), 2);
  EXPECT_EQ(presolved.reduced.rows(), 0) << "the defining rows go, the tightened ones become norm rows";
  ASSERT_EQ(presolved.norm_rows.size(), 2u);
  const auto& budget = presolved.norm_rows[0];  // x0 + 2 |x0 - x1 - 1| <= 4
  EXPECT_DOUBLE_EQ(budget.upper, 4.0);
  ASSERT_EQ(budget.terms.size(), 1u);
  EXPECT_DOUBLE_EQ(budget.terms[0].weight, 2.0);
  EXPECT_DOUBLE_EQ(presolved.eliminated[static_cast<std::size_t>(budget.terms[0].abs)].value.c, 1.0);
  const auto& cap = presolved.norm_rows[1];  // -x0 + |x1| <= 0.5
  EXPECT_DOUBLE_EQ(cap.upper, 0.5);
  ASSERT_EQ(cap.terms.size(), 1u);
  EXPECT_DOUBLE_EQ(presolved.eliminated[static_cast<std::size_t>(cap.terms[0].abs)].value.c, 0.0);
  const auto x = qp_detail::Recover(presolved, {2.0, -1.0}, 4);
  EXPECT_DOUBLE_EQ(x[2], 2.0) << "w = |2 + 1 - 1|";
  EXPECT_DOUBLE_EQ(x[3], 1.0) << "a = |-1|";
}

TEST(AbsPresolve, TheCompoundScopeKeepsTheAbsoluteValueOfOneVariable) {
  const auto presolved = EliminateAbsoluteValues(TwoAbsoluteValues(), AbsScope::kCompound);
  EXPECT_EQ(presolved.reduced.variables(), 3) << "a = |x1| stays";
  ASSERT_EQ(presolved.eliminated.size(), 1u);
  EXPECT_EQ(presolved.eliminated[0].column, 2);
}

TEST(AbsPresolve, LeavesAnAuxiliaryWithACostOrInATwoSidedRow) {
  QpProblem with_cost = TwoAbsoluteValues();
  with_cost.q[2] = 1.0;
  EXPECT_EQ(EliminateAbsoluteValues(with_cost).reduced.variables(), 3) << "w costs";
  QpProblem two_sided = TwoAbsoluteValues();
  two_sided.row_lower[4] = -10.0;  // -10 <= x0 + 2 w <= 4: a larger w may help
  EXPECT_EQ(EliminateAbsoluteValues(two_sided).reduced.variables(), 3);
  QpProblem loosened = TwoAbsoluteValues();
  loosened.constraints.push_back({5, 2, 1.0});  // x0 - a + w >= -0.5: w helps there
  EXPECT_EQ(EliminateAbsoluteValues(loosened).reduced.variables(), 3);
}

TEST(AbsPresolve, EntriesOfAnAuxiliaryThatSumToZeroLeaveARowPlain) {
  QpProblem p = TwoAbsoluteValues();
  const int equal = p.AddRow(1.0, 1.0);  // x0 + w - w = 1: an equality w does not enter
  p.AddConstraint(equal, 0, 1.0);
  p.AddConstraint(equal, 2, 1.0);
  p.AddConstraint(equal, 2, -1.0);
  const auto presolved = EliminateAbsoluteValues(p);
  EXPECT_EQ(presolved.reduced.variables(), 2);
  ASSERT_EQ(presolved.reduced.rows(), 1);
  ASSERT_EQ(presolved.reduced.constraints.size(), 1u);
  EXPECT_EQ(presolved.reduced.constraints[0].column, 0);
  const QpResult dense = MakeDenseSolver()->Solve(p);
  ASSERT_TRUE(dense.ok());
  EXPECT_NEAR(dense.x[0], 1.0, 1e-9);
  EXPECT_LE(p.MaxViolation(dense.x), 1e-9);
}

TEST(AbsPresolve, TheDenseSolverThroughItFindsTheWholeProblemsOptimum) {
  const QpProblem p = TwoAbsoluteValues();
  const QpResult dense = MakeDenseSolver()->Solve(p);
  const QpResult clp = MakeClpSolver()->Solve(p);
  ASSERT_TRUE(dense.ok());
  ASSERT_TRUE(clp.ok());
  EXPECT_NEAR(dense.objective, clp.objective, 1e-7);
  EXPECT_LE(p.MaxViolation(dense.x), 1e-9);
  EXPECT_NEAR(dense.x[2], std::abs(dense.x[0] - dense.x[1] - 1.0), 1e-9);
  // The budget binds: without it x0 = 3 and x1 = -1, and 3 + 2 * 3 > 4.
  EXPECT_NEAR(dense.x[0] + 2.0 * dense.x[2], 4.0, 1e-7);
}

}  // namespace
}  // namespace tandem::control
