// The Clp backend of QpSolver: Clp's primal simplex with a quadratic
// objective (ClpSimplex::primal after loadQuadraticObjective).
#include <coin/ClpSimplex.hpp>
#include <coin/CoinFinite.hpp>

#include <algorithm>
#include <chrono>
#include <numeric>

#include "control/qp/qp_solver.h"

namespace tandem::control {
namespace {

struct ColumnMajor {
  std::vector<CoinBigIndex> start;
  std::vector<int> index;
  std::vector<double> value;
};

// Triplets to compressed sparse columns, duplicates summed; `symmetric`
// mirrors off-diagonal entries so that the matrix holds both triangles.
ColumnMajor ToColumnMajor(const std::vector<QpEntry>& entries, int columns, bool symmetric) {
  std::vector<QpEntry> all = entries;
  if (symmetric) {
    for (const QpEntry& e : entries) {
      if (e.row != e.column) all.push_back({e.column, e.row, e.value});
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const QpEntry& a, const QpEntry& b) {
    return a.column != b.column ? a.column < b.column : a.row < b.row;
  });
  ColumnMajor m;
  m.start.assign(static_cast<std::size_t>(columns) + 1, 0);
  // Clp keeps one of several entries at the same place: sum them first.
  for (std::size_t i = 0; i < all.size(); ++i) {
    const QpEntry& e = all[i];
    if (i > 0 && all[i - 1].row == e.row && all[i - 1].column == e.column) {
      m.value.back() += e.value;
      continue;
    }
    ++m.start[static_cast<std::size_t>(e.column) + 1];
    m.index.push_back(e.row);
    m.value.push_back(e.value);
  }
  for (std::size_t c = 0; c < static_cast<std::size_t>(columns); ++c) m.start[c + 1] += m.start[c];
  return m;
}

std::vector<double> WithClpInfinity(const std::vector<double>& values) {
  std::vector<double> out = values;
  for (double& v : out) {
    if (v >= kQpInfinity) v = COIN_DBL_MAX;
    if (v <= -kQpInfinity) v = -COIN_DBL_MAX;
  }
  return out;
}

class ClpQpSolver final : public QpSolver {
 public:
  explicit ClpQpSolver(const QpLimits& limits) : limits_(limits) {}
  std::string name() const override { return "clp"; }

 private:
  QpResult DoSolve(const QpProblem& problem) const override {
    const auto start = std::chrono::steady_clock::now();
    const int n = problem.variables();
    const ColumnMajor a = ToColumnMajor(problem.constraints, n, false);
    const ColumnMajor p = ToColumnMajor(problem.hessian, n, true);
    const auto lower = WithClpInfinity(problem.lower);
    const auto upper = WithClpInfinity(problem.upper);
    const auto row_lower = WithClpInfinity(problem.row_lower);
    const auto row_upper = WithClpInfinity(problem.row_upper);

    // Clp's quadratic primal calls a problem without any linear cost
    // infeasible (status 1 on feasible stage-1 problems of a follower that
    // sits on its reference, paper.yaml): a cost of 1e-12 on the first
    // variable, which moves the objective by less than 1e-11, gets it solved.
    std::vector<double> linear = problem.q;
    if (n > 0 && std::all_of(linear.begin(), linear.end(), [](double c) { return c == 0.0; })) linear[0] = 1e-12;

    ClpSimplex model;
    model.setLogLevel(0);
    model.loadProblem(n, problem.rows(), a.start.data(), a.index.data(), a.value.data(), lower.data(), upper.data(),
                      linear.data(), row_lower.data(), row_upper.data());
    if (!problem.hessian.empty()) model.loadQuadraticObjective(n, p.start.data(), p.index.data(), p.value.data());
    // Clp's scaling made its quadratic primal stop at a suboptimal vertex on
    // the DMPC's stage-1 problems (objective -15.09 where Ipopt finds
    // -19.69, both feasible); unscaled it agrees with Ipopt to 1e-6.
    model.scaling(0);
    // At Clp's default 1e-7 it ended 2.6e-6 off a row on one catalogue entry (H = 20).
    model.setPrimalTolerance(1e-9);
    // Every solve is bounded: a capped solve is an iteration limit, and the DMPC falls back.
    model.setMaximumIterations(limits_.max_iterations);
    model.setMaximumSeconds(limits_.max_seconds);
    model.primal();

    QpResult result;
    switch (model.status()) {
      case 0: result.status = QpStatus::kOptimal; break;
      case 1: result.status = QpStatus::kInfeasible; break;
      case 3: result.status = QpStatus::kIterationLimit; break;
      default: result.status = QpStatus::kNumericalError; break;
    }
    const double* x = model.primalColumnSolution();
    result.x.assign(x, x + n);
    result.objective = problem.Objective(result.x);
    result.iterations = model.numberIterations();
    result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  QpLimits limits_;
};

}  // namespace

std::unique_ptr<QpSolver> MakeClpSolver(const QpLimits& limits) { return std::make_unique<ClpQpSolver>(limits); }

}  // namespace tandem::control
