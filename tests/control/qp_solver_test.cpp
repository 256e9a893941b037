// One catalogue of QPs with known optima, run against every backend.
#include "control/qp/qp_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

namespace tandem::control {
namespace {

struct CatalogueEntry {
  std::string name;
  std::function<QpProblem()> build;
  std::vector<double> x;  // the known optimum
  double objective;
};

// Problems on bounds, equalities and a coupled Hessian.
std::vector<CatalogueEntry> SmallProblems() {
  return {
      {"bounded_separable",
       [] {
         // 1/2 (x - 1)^2 + 1/2 (y + 2)^2 with x <= 0.5 (constants dropped).
         QpProblem p;
         p.AddVariable(-1.0, 0.0, 0.5);
         p.AddVariable(2.0, -kQpInfinity, kQpInfinity);
         p.AddHessian(0, 0, 1.0);
         p.AddHessian(1, 1, 1.0);
         return p;
       },
       {0.5, -2.0},
       0.125 - 0.5 - 2.0},
      {"equality",
       [] {
         // x^2 + y^2 s.t. x + y = 1.
         QpProblem p;
         p.AddVariable(0.0, -kQpInfinity, kQpInfinity);
         p.AddVariable(0.0, -kQpInfinity, kQpInfinity);
         p.AddHessian(0, 0, 2.0);
         p.AddHessian(1, 1, 2.0);
         const int r = p.AddRow(1.0, 1.0);
         p.AddConstraint(r, 0, 1.0);
         p.AddConstraint(r, 1, 1.0);
         return p;
       },
       {0.5, 0.5},
       0.5},
      {"coupled_hessian_active_row",
       [] {
         // 1/2 x' [[2, 1], [1, 2]] x - x1 - x2 s.t. x1 + x2 <= 0.5.
         QpProblem p;
         p.AddVariable(-1.0, -kQpInfinity, kQpInfinity);
         p.AddVariable(-1.0, -kQpInfinity, kQpInfinity);
         p.AddHessian(0, 0, 2.0);
         p.AddHessian(1, 1, 2.0);
         p.AddHessian(0, 1, 1.0);
         const int r = p.AddRow(-kQpInfinity, 0.5);
         p.AddConstraint(r, 0, 1.0);
         p.AddConstraint(r, 1, 1.0);
         return p;
       },
       {0.25, 0.25},
       -0.3125},
  };
}

// A linear program, entries that add up, and a tracking problem.
std::vector<CatalogueEntry> LargerProblems() {
  return {
      {"linear_program",
       [] {
         // -x - y s.t. x + 2y <= 4, 3x + y <= 6, x, y >= 0.
         QpProblem p;
         p.AddVariable(-1.0, 0.0, kQpInfinity);
         p.AddVariable(-1.0, 0.0, kQpInfinity);
         const int a = p.AddRow(-kQpInfinity, 4.0);
         p.AddConstraint(a, 0, 1.0);
         p.AddConstraint(a, 1, 2.0);
         const int b = p.AddRow(-kQpInfinity, 6.0);
         p.AddConstraint(b, 0, 3.0);
         p.AddConstraint(b, 1, 1.0);
         return p;
       },
       {1.6, 1.2},
       -2.8},
      {"repeated_entries_add_up",
       [] {
         // The coupled problem again, its Hessian and row given in pieces
         // that the backends must sum, as the DMPC builds them.
         QpProblem p;
         p.AddVariable(-1.0, -kQpInfinity, kQpInfinity);
         p.AddVariable(-1.0, -kQpInfinity, kQpInfinity);
         for (int piece = 0; piece < 4; ++piece) {
           p.AddHessian(0, 0, 0.5);
           p.AddHessian(1, 1, 0.5);
           p.AddHessian(1, 0, 0.25);
         }
         const int r = p.AddRow(-kQpInfinity, 0.5);
         p.AddConstraint(r, 0, 0.5);
         p.AddConstraint(r, 0, 0.5);
         p.AddConstraint(r, 1, 1.0);
         return p;
       },
       {0.25, 0.25},
       -0.3125},
      {"tracking_three_steps",
       [] {
         // A small MPC-like problem: sum (u_i - 2)^2 with u_0 + u_1 + u_2 <= 3
         // and u_i in [-1, 1.2]: the optimum spreads the budget evenly.
         QpProblem p;
         for (int i = 0; i < 3; ++i) {
           p.AddVariable(-4.0, -1.0, 1.2);
           p.AddHessian(i, i, 2.0);
         }
         const int r = p.AddRow(-kQpInfinity, 3.0);
         for (int i = 0; i < 3; ++i) p.AddConstraint(r, i, 1.0);
         return p;
       },
       {1.0, 1.0, 1.0},
       3.0 * (1.0 - 4.0)},
  };
}

std::vector<CatalogueEntry> Catalogue() {
  std::vector<CatalogueEntry> all = SmallProblems();
  for (CatalogueEntry& entry : LargerProblems()) all.push_back(std::move(entry));
  return all;
}

class QpBackend : public ::testing::TestWithParam<std::string> {};

TEST_P(QpBackend, SolvesTheCatalogueToItsKnownOptima) {
  const auto solver = MakeQpSolver(*ParseQpBackend(GetParam()));
  for (const CatalogueEntry& entry : Catalogue()) {
    const QpProblem problem = entry.build();
    const QpResult result = solver->Solve(problem);
    ASSERT_EQ(result.status, QpStatus::kOptimal) << entry.name;
    ASSERT_EQ(result.x.size(), entry.x.size()) << entry.name;
    for (std::size_t i = 0; i < entry.x.size(); ++i)
      EXPECT_NEAR(result.x[i], entry.x[i], 1e-6) << entry.name << " x" << i;
    EXPECT_NEAR(result.objective, entry.objective, 1e-6) << entry.name;
    EXPECT_LT(problem.MaxViolation(result.x), 1e-7) << entry.name;
  }
}

TEST_P(QpBackend, ReportsAnInfeasibleProblem) {
  QpProblem p;
  p.AddVariable(1.0, -kQpInfinity, kQpInfinity);
  p.AddHessian(0, 0, 1.0);
  const int a = p.AddRow(1.0, kQpInfinity);
  p.AddConstraint(a, 0, 1.0);
  const int b = p.AddRow(-kQpInfinity, 0.0);
  p.AddConstraint(b, 0, 1.0);
  EXPECT_NE(MakeQpSolver(*ParseQpBackend(GetParam()))->Solve(p).status, QpStatus::kOptimal);
}

TEST_P(QpBackend, RejectsMisuseBeforeSolving) {
  QpProblem p;
  p.AddVariable(1.0, 0.0, 1.0);
  p.hessian.push_back({0, 3, 1.0});
  EXPECT_THROW(MakeQpSolver(*ParseQpBackend(GetParam()))->Solve(p), std::invalid_argument);
}

TEST(QpLimits, ACappedSolveIsAnIterationLimit) {
  // The catalogue's tracking problem needs more than one step from every backend.
  const auto catalogue = Catalogue();
  const auto tracking = std::find_if(catalogue.begin(), catalogue.end(),
                                     [](const CatalogueEntry& e) { return e.name == "tracking_three_steps"; });
  ASSERT_NE(tracking, catalogue.end());
  const QpProblem p = tracking->build();
  EXPECT_EQ(MakeDenseSolver({1, 1.0})->Solve(p).status, QpStatus::kIterationLimit);
  EXPECT_EQ(MakeDenseSolver({2000, 0.0})->Solve(p).status, QpStatus::kIterationLimit) << "the time cap";
  EXPECT_EQ(MakeDenseSolver({2000, 1.0})->Solve(p).status, QpStatus::kOptimal) << "within both caps";
  EXPECT_EQ(MakeClpSolver({1, 1.0})->Solve(p).status, QpStatus::kIterationLimit);
  IpoptOptions ipopt;
  ipopt.max_iterations = 1;
  EXPECT_EQ(MakeIpoptSolver(ipopt)->Solve(p).status, QpStatus::kIterationLimit);
}

INSTANTIATE_TEST_SUITE_P(Backends, QpBackend, ::testing::Values("clp", "ipopt", "dense"),
                         [](const ::testing::TestParamInfo<std::string>& param_info) { return param_info.param; });

}  // namespace
}  // namespace tandem::control
