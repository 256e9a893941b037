#include "network/milp.h"

#include <stdexcept>

namespace tandem::network {
namespace {

void CheckSize(std::size_t got, int expected, const char* what) {
  if (got != static_cast<std::size_t>(expected)) {
    throw std::invalid_argument(std::string("MILP ") + what + ": expected " + std::to_string(expected) + ", got " +
                                std::to_string(got));
  }
}

}  // namespace

int MilpProblem::AddColumn(double cost, double low, double high, bool is_integer) {
  objective.push_back(cost);
  lower.push_back(low);
  upper.push_back(high);
  integer.push_back(is_integer);
  return columns() - 1;
}

int MilpProblem::AddRow(double low, double high) {
  row_lower.push_back(low);
  row_upper.push_back(high);
  return rows() - 1;
}

std::string MilpStatusName(MilpStatus status) {
  switch (status) {
    case MilpStatus::kOptimal: return "optimal";
    case MilpStatus::kFeasible: return "feasible";
    case MilpStatus::kInfeasible: return "infeasible";
    case MilpStatus::kLimitReached: return "limit_reached";
    case MilpStatus::kError: return "error";
  }
  return "error";
}

MilpResult MilpSolver::Solve(const MilpProblem& problem, const std::vector<double>& warm_start) const {
  const int n = problem.columns();
  CheckSize(problem.lower.size(), n, "column lower bounds");
  CheckSize(problem.upper.size(), n, "column upper bounds");
  CheckSize(problem.integer.size(), n, "integrality flags");
  CheckSize(problem.row_upper.size(), problem.rows(), "row upper bounds");
  if (!warm_start.empty()) CheckSize(warm_start.size(), n, "warm start");
  for (const auto& e : problem.entries) {
    if (e.row < 0 || e.row >= problem.rows() || e.column < 0 || e.column >= n) {
      throw std::invalid_argument("MILP entry (" + std::to_string(e.row) + ", " + std::to_string(e.column) +
                                  "): expected row < " + std::to_string(problem.rows()) + " and column < " +
                                  std::to_string(n));
    }
  }
  return DoSolve(problem, warm_start);
}

}  // namespace tandem::network
