// The dense backend of QpSolver: the QP as Eigen matrices, solved by
// Goldfarb and Idnani's dual active-set method (goldfarb_idnani.h).
// Tandem's own solver; Clp and Ipopt check it (tests/control/qp_catalogue_test.cpp).
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include "control/qp/abs_presolve.h"
#include "control/qp/goldfarb_idnani.h"
#include "control/qp/qp_solver.h"

namespace tandem::control {
namespace {

using qp_detail::DenseQp;
using qp_detail::DenseStatus;

constexpr double kFeasibilityTolerance = 1e-10;
constexpr double kAcceptedViolation = 1e-7;
// Variables the objective does not curve (the DMPC's boxes, stage 2's K,
// and |K| and w where the presolve keeps them) get this much curvature, so
// that the method's strict convexity holds; it moves the objective by
// 1e-8 / 2 * x_i^2 for each such x_i, below stage 1's tie-break 1e-6 K^2
// that decides among equal plans (docs/method.md 2.5). (1e-9 broke down on
// 1 of 95 catalogue entries; 1e-8 and 1e-7 on none.) Absolute, not relative
// to the largest curvature: the soft fallback's slack penalty (2e4) would
// make a relative one outweigh the tie-break.
constexpr double kRegularisation = 1e-8;

// A sparse row over the scaled variables.
qp_detail::SparseRow Scaled(qp_detail::SparseRow row, const Eigen::VectorXd& scale) {
  for (auto& [column, value] : row) value *= scale(column);
  return row;
}

// The objective in scaled variables y = x / scale: each curved variable gets
// unit curvature, so that the soft fallback's slack penalty (curvature 2e4)
// and the inputs' (about 0.2) do not strain the factorisation side by side.
void ScaledObjective(const QpProblem& p, DenseQp& qp, Eigen::VectorXd& scale) {
  const int n = p.variables();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(2 * p.hessian.size() + static_cast<std::size_t>(n));
  for (const QpEntry& e : p.hessian) {
    entries.emplace_back(e.row, e.column, e.value);
    if (e.row != e.column) entries.emplace_back(e.column, e.row, e.value);
  }
  qp.G.resize(n, n);
  qp.G.setFromTriplets(entries.begin(), entries.end());  // duplicates summed in the order given
  scale = Eigen::VectorXd::Ones(n);
  for (int i = 0; i < n; ++i) {
    if (qp.G.coeff(i, i) > 0.0) scale(i) = 1.0 / std::sqrt(qp.G.coeff(i, i));
  }
  bool uncurved = false;
  for (int j = 0; j < n; ++j) {
    bool zero = true;
    for (Eigen::SparseMatrix<double>::InnerIterator e(qp.G, j); e; ++e) {
      e.valueRef() = scale(e.row()) * e.value() * scale(j);
      zero = zero && e.value() == 0.0;
    }
    uncurved = uncurved || zero;
  }
  if (uncurved) {
    entries.clear();
    for (int j = 0; j < n; ++j) {
      bool zero = true;
      for (Eigen::SparseMatrix<double>::InnerIterator e(qp.G, j); e; ++e) {
        entries.emplace_back(e.row(), j, e.value());
        zero = zero && e.value() == 0.0;
      }
      if (zero) entries.emplace_back(j, j, kRegularisation);
    }
    qp.G.setFromTriplets(entries.begin(), entries.end());
  }
  qp.a = scale.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(p.q.data(), n));
}

// The presolved QP in scaled variables (ScaledObjective); its norm rows are
// moved in.
DenseQp ToDense(qp_detail::Presolved& presolved, Eigen::VectorXd& scale) {
  const QpProblem& p = presolved.reduced;
  const int n = p.variables();
  DenseQp qp;
  ScaledObjective(p, qp, scale);

  // Each row as its sparse normal (column, value), duplicates summed in the
  // order given and sorted by column (qp_detail::RowsOf), and each bound as
  // a unit normal. A two-sided row is two inequalities, an equal one an
  // equality.
  const qp_detail::RowEntries rows = qp_detail::RowsOf(p);
  qp_detail::SparseRow units(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) units[static_cast<std::size_t>(i)] = {i, 1.0};
  struct Normal {
    const std::pair<int, double>* begin;
    const std::pair<int, double>* end;
    bool in_scaled_variables;  // a bound's unit normal is; a row's entries get the scale
  };
  std::vector<std::pair<Normal, double>> equal;
  std::vector<std::tuple<Normal, double, double>> at_least;  // normal, sign, bound
  at_least.reserve(static_cast<std::size_t>(2 * (p.rows() + n)));
  auto add = [&](Normal normal, double low, double high) {
    if (low > -kQpInfinity && high < kQpInfinity && low == high) {
      equal.push_back({normal, low});
      return;
    }
    if (low > -kQpInfinity) at_least.push_back({normal, 1.0, low});
    if (high < kQpInfinity) at_least.push_back({normal, -1.0, -high});
  };
  for (int r = 0; r < p.rows(); ++r) {
    add({rows.begin(r), rows.end(r), false}, p.row_lower[static_cast<std::size_t>(r)],
        p.row_upper[static_cast<std::size_t>(r)]);
  }
  for (int i = 0; i < n; ++i) {
    const double low = p.lower[static_cast<std::size_t>(i)];
    const double high = p.upper[static_cast<std::size_t>(i)];
    add({&units[static_cast<std::size_t>(i)], &units[static_cast<std::size_t>(i)] + 1, true},
        low > -kQpInfinity ? low / scale(i) : low, high < kQpInfinity ? high / scale(i) : high);
  }
  qp.CE = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(equal.size()));
  qp.bE.resize(static_cast<Eigen::Index>(equal.size()));
  for (std::size_t k = 0; k < equal.size(); ++k) {
    for (const auto* e = equal[k].first.begin; e != equal[k].first.end; ++e) {
      const double value = equal[k].first.in_scaled_variables ? e->second : e->second * scale(e->first);
      qp.CE(e->first, static_cast<Eigen::Index>(k)) = value;
    }
    qp.bE(static_cast<Eigen::Index>(k)) = equal[k].second;
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(rows.entries.size() * 2 + static_cast<std::size_t>(2 * n));
  qp.bI.resize(static_cast<Eigen::Index>(at_least.size()));
  for (std::size_t k = 0; k < at_least.size(); ++k) {
    const auto& [normal, sign, bound] = at_least[k];
    for (const auto* e = normal.begin; e != normal.end; ++e) {
      const double value = normal.in_scaled_variables ? e->second : e->second * scale(e->first);
      if (value != 0.0) entries.emplace_back(e->first, static_cast<Eigen::Index>(k), sign * value);
    }
    qp.bI(static_cast<Eigen::Index>(k)) = bound;
  }
  qp.CI.resize(n, static_cast<Eigen::Index>(at_least.size()));
  qp.CI.setFromTriplets(entries.begin(), entries.end());
  qp.norm_rows = std::move(presolved.norm_rows);
  for (qp_detail::NormRow& row : qp.norm_rows) row.linear = Scaled(std::move(row.linear), scale);
  qp.abs_values.reserve(presolved.eliminated.size());
  for (const auto& eliminated : presolved.eliminated)
    qp.abs_values.push_back({Scaled(eliminated.value.s, scale), eliminated.value.c});
  return qp;
}

// glibc gives blocks above 128 kB back to the system when they are freed,
// so each solve's n x n matrices (G, J, R: 420 kB each at H = 20) were
// page-faulted in anew: 12 % of a follower step at H = 20. Asked once per
// process to keep up to 64 MB (H = 20 ran about a quarter faster).
void KeepFreedMemory() {
#ifdef __GLIBC__
  static const bool kept = [] {
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    return true;
  }();
  static_cast<void>(kept);
#endif
}

class DenseQpSolver final : public QpSolver {
 public:
  explicit DenseQpSolver(const QpLimits& limits) : limits_(limits) { KeepFreedMemory(); }
  std::string name() const override { return "dense"; }
  bool thread_safe() const override { return true; }  // no state: everything lives in DoSolve

 private:
  // With every absolute value taken out first; where that ends at a cap or
  // off the rows, again with the promise's |K| kept, in the time left
  // (docs/control.md, "Dense").
  QpResult DoSolve(const QpProblem& problem) const override {
    const auto start = std::chrono::steady_clock::now();
    QpResult result = Attempt(problem, qp_detail::AbsScope::kEvery, limits_.max_seconds);
    const bool retry = result.status == QpStatus::kIterationLimit || result.status == QpStatus::kNumericalError;
    const double left = limits_.max_seconds - Seconds(start);
    if (retry && left > 0.0) {
      const int first = result.iterations;
      result = Attempt(problem, qp_detail::AbsScope::kCompound, left);
      result.iterations += first;
    }
    result.solve_time_s = Seconds(start);
    return result;
  }

  static double Seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
  }

  QpResult Attempt(const QpProblem& problem, qp_detail::AbsScope scope, double max_seconds) const {
    qp_detail::Presolved presolved = qp_detail::EliminateAbsoluteValues(problem, scope);
    Eigen::VectorXd scale;
    const DenseQp qp = ToDense(presolved, scale);
    auto solution = qp_detail::SolveGoldfarbIdnani(qp, kFeasibilityTolerance, limits_.max_iterations, max_seconds);
    QpResult result;
    switch (solution.status) {
      case DenseStatus::kOptimal: result.status = QpStatus::kOptimal; break;
      case DenseStatus::kInfeasible: result.status = QpStatus::kInfeasible; break;
      case DenseStatus::kIterationLimit: result.status = QpStatus::kIterationLimit; break;
      case DenseStatus::kNotPositiveDefinite: result.status = QpStatus::kNumericalError; break;
    }
    if (solution.x.size() == scale.size()) {
      solution.x = solution.x.cwiseProduct(scale);
      result.x = qp_detail::Recover(presolved, {solution.x.data(), solution.x.data() + solution.x.size()},
                                    problem.variables());
    } else {
      result.x.assign(static_cast<std::size_t>(problem.variables()), 0.0);
    }
    // A breakdown of the factorisation shows as a point off the constraints:
    // it is a numerical error then, never a solution (the DMPC falls back).
    if (result.ok() && problem.MaxViolation(result.x) > kAcceptedViolation) result.status = QpStatus::kNumericalError;
    result.objective = problem.Objective(result.x);
    result.iterations = solution.iterations;
    return result;
  }

  QpLimits limits_;
};

}  // namespace

std::unique_ptr<QpSolver> MakeDenseSolver(const QpLimits& limits) { return std::make_unique<DenseQpSolver>(limits); }

}  // namespace tandem::control
