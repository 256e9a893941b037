// The CBC backend of MilpSolver, through the C interfaces of CBC and Clp.
#include <coin/Cbc_C_Interface.h>
#include <coin/Clp_C_Interface.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include <optional>

#include "network/milp.h"

namespace tandem::network {
namespace {

constexpr double kIntegralityTolerance = 1e-9;

// The problem in compressed sparse columns, as Clp and CBC load it.
struct ColumnMajor {
  std::vector<CoinBigIndex> start;
  std::vector<int> row;
  std::vector<double> value;
};

ColumnMajor ToColumnMajor(const MilpProblem& problem) {
  const int n = problem.columns();
  std::vector<int> order(problem.entries.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return problem.entries[static_cast<std::size_t>(a)].column < problem.entries[static_cast<std::size_t>(b)].column;
  });
  ColumnMajor matrix;
  matrix.start.assign(static_cast<std::size_t>(n) + 1, 0);
  matrix.row.reserve(order.size());
  matrix.value.reserve(order.size());
  for (int i : order) {
    const auto& e = problem.entries[static_cast<std::size_t>(i)];
    ++matrix.start[static_cast<std::size_t>(e.column) + 1];
    matrix.row.push_back(e.row);
    matrix.value.push_back(e.value);
  }
  for (std::size_t c = 0; c < static_cast<std::size_t>(n); ++c) matrix.start[c + 1] += matrix.start[c];
  return matrix;
}

// Solves the LP relaxation with Clp. When its optimum is integral it is the
// MILP's optimum too, and branch and bound has nothing to add: R-PNC's
// schedules are mostly of that kind, and CBC's set-up alone costs about a
// millisecond. Returns nothing when the relaxation is fractional or Clp fails.
std::optional<MilpResult> SolveIntegralRelaxation(const MilpProblem& problem, const ColumnMajor& matrix,
                                                  const MilpOptions& options) {
  Clp_Simplex* lp = Clp_newModel();
  Clp_setLogLevel(lp, 0);
  Clp_loadProblem(lp, problem.columns(), problem.rows(), matrix.start.data(), matrix.row.data(), matrix.value.data(),
                  problem.lower.data(), problem.upper.data(), problem.objective.data(), problem.row_lower.data(),
                  problem.row_upper.data());
  if (!options.presolve) {
    Clp_dual(lp, 0);
  } else if (problem.columns() > options.primal_above_columns) {
    Clp_initialPrimalSolve(lp);
  } else {
    Clp_initialSolve(lp);
  }
  std::optional<MilpResult> result;
  if (Clp_status(lp) == 0) {
    const double* x = Clp_primalColumnSolution(lp);
    bool integral = true;
    for (int c = 0; c < problem.columns() && integral; ++c) {
      if (problem.integer[static_cast<std::size_t>(c)]) {
        integral = std::abs(x[c] - std::round(x[c])) <= kIntegralityTolerance;
      }
    }
    if (integral) {
      MilpResult integral_result;
      integral_result.status = MilpStatus::kOptimal;
      integral_result.x.assign(x, x + problem.columns());
      for (int c = 0; c < problem.columns(); ++c) {
        if (problem.integer[static_cast<std::size_t>(c)])
          integral_result.x[static_cast<std::size_t>(c)] = std::round(x[c]);
      }
      integral_result.objective = Clp_objectiveValue(lp);
      integral_result.by_relaxation = true;
      result = integral_result;
    }
  } else if (Clp_status(lp) == 1) {
    MilpResult infeasible;
    infeasible.status = MilpStatus::kInfeasible;  // the relaxation is infeasible, so is the MILP
    result = infeasible;
  }
  Clp_deleteModel(lp);
  return result;
}

class CbcSolver final : public MilpSolver {
 public:
  explicit CbcSolver(const MilpOptions& options) : options_(options) {}

 private:
  MilpResult DoSolve(const MilpProblem& problem, const std::vector<double>& warm_start) const override {
    const auto start = std::chrono::steady_clock::now();
    MilpResult result;
    const int n = problem.columns();
    if (n == 0) {
      result.status = MilpStatus::kOptimal;
      return result;
    }
    const ColumnMajor matrix = ToColumnMajor(problem);
    if (auto relaxed = SolveIntegralRelaxation(problem, matrix, options_)) {
      result = *relaxed;
      result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return result;
    }

    Cbc_Model* model = Cbc_newModel();
    Cbc_setLogLevel(model, 0);
    Cbc_setParameter(model, "logLevel", "0");
    Cbc_setParameter(model, "slogLevel", "0");
    Cbc_setMaximumSeconds(model, options_.time_limit_s);
    // Small problems: CBC's preprocessing, cut generation and heuristics
    // cost more than the search they save (measured: 8.7 ms -> 1.8 ms per
    // step on the paper's network, same optima).
    Cbc_setParameter(model, "preprocess", "off");
    Cbc_setParameter(model, "cuts", "off");
    Cbc_setParameter(model, "heuristicsOnOff", "off");
    Cbc_loadProblem(model, n, problem.rows(), matrix.start.data(), matrix.row.data(), matrix.value.data(),
                    problem.lower.data(), problem.upper.data(), problem.objective.data(), problem.row_lower.data(),
                    problem.row_upper.data());
    for (int c = 0; c < n; ++c) {
      if (problem.integer[static_cast<std::size_t>(c)]) Cbc_setInteger(model, c);
    }
    if (!warm_start.empty()) Cbc_setInitialSolution(model, warm_start.data());
    Cbc_solve(model);

    const double* solution = Cbc_getColSolution(model);
    if (Cbc_isProvenOptimal(model)) {
      result.status = MilpStatus::kOptimal;
    } else if (Cbc_isProvenInfeasible(model)) {
      result.status = MilpStatus::kInfeasible;
    } else if (Cbc_status(model) == 1) {
      result.status = Cbc_getObjValue(model) < kMilpInfinity && solution != nullptr ? MilpStatus::kFeasible
                                                                                    : MilpStatus::kLimitReached;
    } else {
      result.status = MilpStatus::kError;
    }
    if (result.has_solution() && solution != nullptr) {
      result.x.assign(solution, solution + n);
      result.objective = Cbc_getObjValue(model);
    } else if (result.status == MilpStatus::kFeasible) {
      result.status = MilpStatus::kLimitReached;
    }
    result.nodes = Cbc_getNodeCount(model);
    Cbc_deleteModel(model);
    result.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  MilpOptions options_;
};

}  // namespace

std::unique_ptr<MilpSolver> MakeCbcSolver(const MilpOptions& options) { return std::make_unique<CbcSolver>(options); }

}  // namespace tandem::network
