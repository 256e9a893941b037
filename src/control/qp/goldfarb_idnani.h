#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <vector>

#include "control/qp/abs_presolve.h"

// The dual active-set method of Goldfarb and Idnani (1983) for strictly
// convex QPs, dense, on Eigen:
//   minimise 1/2 x' G x + a' x  s.t.  CE' x = bE,  CI' x >= bI,
// G positive definite; the constraints are the columns of CE and CI. It
// starts from the unconstrained minimum and adds one violated constraint at
// a time (the most violated per unit length of its normal), keeping every
// iterate dual feasible, so it ends in a
// finite number of steps at the optimum, or proves the problem infeasible.
// Norm rows stand for their (finitely many) facets, so the same holds.
// Internal to control/qp: DenseQpSolver builds these from a QpProblem.
namespace tandem::control::qp_detail {

struct DenseQp {
  // Both triangles, sparse: in the DMPC only the plan's block is coupled,
  // and Metric (gi_factors.h) factorises that block alone.
  Eigen::SparseMatrix<double> G;
  Eigen::VectorXd a;
  Eigen::MatrixXd CE;  // n x equalities
  Eigen::VectorXd bE;
  // n x inequalities, sparse: a DMPC row touches a few variables, and the
  // slacks of every inequality are computed at every step.
  Eigen::SparseMatrix<double> CI;
  Eigen::VectorXd bI;
  // Norm rows (abs_presolve.h), linear'x + sum_t weight_t |s_t'x - c_t| <=
  // upper, over the absolute values |s_t'x - c_t| they share: each row is
  // enforced through its most violated facet (the signs of s_t'x - c_t at
  // the iterate), one facet at a time, as an inequality of its own.
  std::vector<AbsValue> abs_values;
  std::vector<NormRow> norm_rows;
};

enum class DenseStatus { kOptimal, kInfeasible, kIterationLimit, kNotPositiveDefinite };

struct DenseSolution {
  DenseStatus status{DenseStatus::kNotPositiveDefinite};
  Eigen::VectorXd x;
  int iterations{0};
};

// `feasibility_tolerance`: how far below bI an inequality may end
// (absolute). `max_iterations` bounds the constraints added and dropped,
// `max_seconds` the wall time (checked at every iteration); either ends the
// solve with kIterationLimit.
DenseSolution SolveGoldfarbIdnani(const DenseQp& qp, double feasibility_tolerance, int max_iterations,
                                  double max_seconds);

}  // namespace tandem::control::qp_detail
