#pragma once

#include <string>
#include <vector>

// A sparse convex quadratic program and its result, as value types:
//   minimise 1/2 x' P x + q' x   s.t.  row_lower <= A x <= row_upper,
//                                      lower <= x <= upper.
// The solvers behind QpSolver (qp_solver.h) never show in this header.
namespace tandem::control {

constexpr double kQpInfinity = 1e30;

struct QpEntry {
  int row{};
  int column{};
  double value{};
};

struct QpProblem {
  std::vector<double> q;
  std::vector<double> lower;
  std::vector<double> upper;
  std::vector<QpEntry> hessian;      // P, upper triangle only (row <= column)
  std::vector<QpEntry> constraints;  // A
  std::vector<double> row_lower;
  std::vector<double> row_upper;

  int variables() const { return static_cast<int>(q.size()); }
  int rows() const { return static_cast<int>(row_lower.size()); }

  int AddVariable(double linear_cost, double low, double high);
  int AddRow(double low, double high);
  void AddConstraint(int row, int column, double value) { constraints.push_back({row, column, value}); }
  // Adds value to P(i, j) and P(j, i); for i == j, to the diagonal once.
  void AddHessian(int i, int j, double value);
  double Objective(const std::vector<double>& x) const;
  // The largest violation of a row or a bound at x (0 when feasible).
  double MaxViolation(const std::vector<double>& x) const;
};

enum class QpStatus { kOptimal, kInfeasible, kIterationLimit, kNumericalError };
std::string QpStatusName(QpStatus status);

struct QpResult {
  QpStatus status{QpStatus::kNumericalError};
  std::vector<double> x;
  double objective{};
  int iterations{};
  double solve_time_s{};
  bool ok() const { return status == QpStatus::kOptimal; }
};

}  // namespace tandem::control
