#include "control/qp/qp_solver.h"

#include <stdexcept>

namespace tandem::control {
namespace {

void CheckSize(std::size_t got, int expected, const char* what) {
  if (got != static_cast<std::size_t>(expected)) {
    throw std::invalid_argument(std::string("QP ") + what + ": expected " + std::to_string(expected) + ", got " +
                                std::to_string(got));
  }
}

void CheckEntries(const std::vector<QpEntry>& entries, int rows, int columns, const char* what) {
  for (const QpEntry& e : entries) {
    if (e.row < 0 || e.row >= rows || e.column < 0 || e.column >= columns) {
      throw std::invalid_argument(std::string("QP ") + what + " entry (" + std::to_string(e.row) + ", " +
                                  std::to_string(e.column) + "): expected row < " + std::to_string(rows) +
                                  " and column < " + std::to_string(columns));
    }
  }
}

}  // namespace

QpResult QpSolver::Solve(const QpProblem& problem) const {
  const int n = problem.variables();
  CheckSize(problem.lower.size(), n, "variable lower bounds");
  CheckSize(problem.upper.size(), n, "variable upper bounds");
  CheckSize(problem.row_upper.size(), problem.rows(), "row upper bounds");
  CheckEntries(problem.constraints, problem.rows(), n, "constraint");
  CheckEntries(problem.hessian, n, n, "Hessian");
  for (const QpEntry& e : problem.hessian) {
    if (e.row > e.column) throw std::invalid_argument("QP Hessian: expected the upper triangle only (row <= column)");
  }
  return DoSolve(problem);
}

std::string QpBackendName(QpBackend backend) {
  switch (backend) {
    case QpBackend::kClp: return "clp";
    case QpBackend::kIpopt: return "ipopt";
    case QpBackend::kDense: return "dense";
  }
  return "clp";
}

std::optional<QpBackend> ParseQpBackend(const std::string& name) {
  for (QpBackend backend : {QpBackend::kClp, QpBackend::kIpopt, QpBackend::kDense}) {
    if (QpBackendName(backend) == name) return backend;
  }
  return std::nullopt;
}

std::vector<std::string> QpBackendNames() { return {"clp", "ipopt", "dense"}; }

std::unique_ptr<QpSolver> MakeQpSolver(QpBackend backend) {
  switch (backend) {
    case QpBackend::kClp: return MakeClpSolver();
    case QpBackend::kIpopt: return MakeIpoptSolver();
    case QpBackend::kDense: return MakeDenseSolver();
  }
  return MakeClpSolver();
}

}  // namespace tandem::control
