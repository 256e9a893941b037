#include "control/qp/qp_problem.h"

#include <algorithm>
#include <cmath>

namespace tandem::control {

int QpProblem::AddVariable(double linear_cost, double low, double high) {
  q.push_back(linear_cost);
  lower.push_back(low);
  upper.push_back(high);
  return variables() - 1;
}

int QpProblem::AddRow(double low, double high) {
  row_lower.push_back(low);
  row_upper.push_back(high);
  return rows() - 1;
}

void QpProblem::AddHessian(int i, int j, double value) { hessian.push_back({std::min(i, j), std::max(i, j), value}); }

double QpProblem::Objective(const std::vector<double>& x) const {
  double value = 0.0;
  for (int i = 0; i < variables(); ++i) value += q[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
  for (const QpEntry& e : hessian) {
    const double xi = x[static_cast<std::size_t>(e.row)];
    const double xj = x[static_cast<std::size_t>(e.column)];
    value += e.row == e.column ? 0.5 * e.value * xi * xi : e.value * xi * xj;
  }
  return value;
}

double QpProblem::MaxViolation(const std::vector<double>& x) const {
  std::vector<double> ax(static_cast<std::size_t>(rows()), 0.0);
  for (const QpEntry& e : constraints)
    ax[static_cast<std::size_t>(e.row)] += e.value * x[static_cast<std::size_t>(e.column)];
  double worst = 0.0;
  for (int r = 0; r < rows(); ++r) {
    const auto i = static_cast<std::size_t>(r);
    worst = std::max({worst, row_lower[i] - ax[i], ax[i] - row_upper[i]});
  }
  for (int c = 0; c < variables(); ++c) {
    const auto i = static_cast<std::size_t>(c);
    worst = std::max({worst, lower[i] - x[i], x[i] - upper[i]});
  }
  return worst;
}

std::string QpStatusName(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kNumericalError: return "numerical_error";
  }
  return "numerical_error";
}

}  // namespace tandem::control
