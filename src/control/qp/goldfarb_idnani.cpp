#include "control/qp/goldfarb_idnani.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace tandem::control::qp_detail {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

using SparseColumn = Eigen::SparseVector<double>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDependent = 1e-16;
constexpr double kRoundingViolation = 1e-7;

// The factors of the method: J with J J' = G^-1, whose first q columns span
// the active normals N, and R upper triangular with J' N = [R; 0].
class Factors {
 public:
  Factors(const MatrixXd& j, int n) : J(j), R(MatrixXd::Zero(n, n)), n_(n) {}

  // d = J' np for a constraint normal np.
  VectorXd Project(const VectorXd& normal) const { return J.transpose() * normal; }
  VectorXd Project(const SparseColumn& normal) const {
    VectorXd d = VectorXd::Zero(n_);
    for (SparseColumn::InnerIterator it(normal); it; ++it) d += it.value() * J.row(it.index()).transpose();
    return d;
  }
  // The primal step direction z = J2 d2 (the null space of the active normals).
  VectorXd PrimalStep(const VectorXd& d) const { return J.rightCols(n_ - q) * d.tail(n_ - q); }
  // The dual step direction r = R^-1 d1.
  VectorXd DualStep(const VectorXd& d) const {
    return R.topLeftCorner(q, q).triangularView<Eigen::Upper>().solve(d.head(q));
  }

  // Adds the constraint whose d = J' np is given: rotations make d zero
  // below position q; the rest of d is R's new column.
  void Add(VectorXd d) {
    for (int j = n_ - 1; j > q; --j) {
      const double h = std::hypot(d(j - 1), d(j));
      if (h == 0.0) continue;
      const double c = d(j - 1) / h;
      const double s = d(j) / h;
      d(j - 1) = h;
      d(j) = 0.0;
      const VectorXd left = J.col(j - 1);
      J.col(j - 1) = c * left + s * J.col(j);
      J.col(j) = -s * left + c * J.col(j);
    }
    R.col(q).head(q + 1) = d.head(q + 1);
    ++q;
  }

  // Drops active constraint k: R loses column k, and rotations of its rows
  // (and of J's columns) make it triangular again.
  void Drop(int k) {
    for (int col = k; col < q - 1; ++col) R.col(col) = R.col(col + 1);
    R.col(q - 1).setZero();
    for (int j = k; j < q - 1; ++j) {
      const double h = std::hypot(R(j, j), R(j + 1, j));
      if (h == 0.0) continue;
      const double c = R(j, j) / h;
      const double s = R(j + 1, j) / h;
      for (int l = j; l < q - 1; ++l) {
        const double top = R(j, l);
        R(j, l) = c * top + s * R(j + 1, l);
        R(j + 1, l) = -s * top + c * R(j + 1, l);
      }
      R(j + 1, j) = 0.0;
      const VectorXd left = J.col(j);
      J.col(j) = c * left + s * J.col(j + 1);
      J.col(j + 1) = -s * left + c * J.col(j + 1);
    }
    R.row(q - 1).setZero();
    --q;
  }

  MatrixXd J;
  MatrixXd R;
  int q{0};

 private:
  int n_;
};

}  // namespace

DenseSolution SolveGoldfarbIdnani(const DenseQp& qp, double feasibility_tolerance, int max_iterations,
                                  double max_seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_seconds);
  auto capped = [&](int iterations) {
    return iterations >= max_iterations || std::chrono::steady_clock::now() > deadline;
  };
  DenseSolution out;
  const int n = static_cast<int>(qp.G.rows());
  const Eigen::LLT<MatrixXd> cholesky(qp.G);
  if (cholesky.info() != Eigen::Success) return out;
  // J = L^-T, so J J' = G^-1; the unconstrained minimum x = -G^-1 a.
  Factors f(cholesky.matrixU().solve(MatrixXd::Identity(n, n)), n);
  VectorXd x = -(f.J * (f.J.transpose() * qp.a));
  VectorXd u = VectorXd::Zero(n);  // multipliers of the active constraints, in order
  std::vector<int> active;         // -1 - e for equality e, else the inequality's index

  // Equalities first: each is added with a full step, and never dropped.
  for (int e = 0; e < qp.CE.cols(); ++e) {
    const VectorXd normal = qp.CE.col(e);
    const VectorXd d = f.Project(normal);
    const VectorXd z = f.PrimalStep(d);
    const VectorXd r = f.DualStep(d);
    const double zn = z.dot(normal);
    if (std::abs(zn) <= kDependent * d.squaredNorm()) {
      // Dependent on those before: consistent, or the problem is infeasible.
      if (std::abs(normal.dot(x) - qp.bE(e)) > feasibility_tolerance) out.status = DenseStatus::kInfeasible;
      if (out.status == DenseStatus::kInfeasible) return out;
      continue;
    }
    const double t = (qp.bE(e) - normal.dot(x)) / zn;
    x += t * z;
    u.head(f.q) -= t * r;
    f.Add(d);
    u(f.q - 1) = t;
    active.push_back(-1 - e);
  }

  std::vector<bool> is_active(static_cast<std::size_t>(qp.CI.cols()), false);
  std::vector<bool> set_aside(static_cast<std::size_t>(qp.CI.cols()), false);
  for (out.iterations = 0;; ++out.iterations) {
    if (capped(out.iterations)) {
      out.status = DenseStatus::kIterationLimit;
      out.x = x;
      return out;
    }
    // The most violated inactive inequality.
    const VectorXd slack = qp.CI.transpose() * x - qp.bI;
    int p = -1;
    double worst = -feasibility_tolerance;
    for (int i = 0; i < slack.size(); ++i) {
      if (!is_active[static_cast<std::size_t>(i)] && !set_aside[static_cast<std::size_t>(i)] && slack(i) < worst) {
        worst = slack(i);
        p = i;
      }
    }
    if (p < 0) break;
    const SparseColumn normal = qp.CI.col(p);
    double u_new = 0.0;
    double s_p = worst;
    while (true) {
      const VectorXd d = f.Project(normal);
      const VectorXd z = f.PrimalStep(d);
      const VectorXd r = f.DualStep(d);
      // Partial step: the largest the active inequalities' multipliers allow.
      double t1 = kInf;
      int k = -1;
      for (int j = 0; j < f.q; ++j) {
        if (active[static_cast<std::size_t>(j)] < 0 || r(j) <= 0.0) continue;
        const double ratio = u(j) / r(j);
        if (ratio < t1) {
          t1 = ratio;
          k = j;
        }
      }
      // Full step: what makes constraint p hold with equality.
      // z' np = |d2|^2: p lies in the span of the active normals when d2
      // vanishes against d (then only the dual step is taken). A looser test
      // (1e-14) took 23 of 503 recorded DMPC problems off the optimum.
      const double zn = normal.dot(z);
      const double t2 = zn > kDependent * d.squaredNorm() ? -s_p / zn : kInf;
      if (t1 == kInf && t2 == kInf) {
        // p depends on the active constraints and no multiplier can give
        // way. A violation at rounding level (the DMPC's duplicate rows, at
        // 1e-8) is accepted and p set aside; a real one proves infeasibility.
        if (-s_p <= kRoundingViolation * (1.0 + std::abs(qp.bI(p)))) {
          set_aside[static_cast<std::size_t>(p)] = true;
          break;
        }
        out.status = DenseStatus::kInfeasible;
        out.x = x;
        return out;
      }
      const double t = std::min(t1, t2);
      if (t2 < kInf) x += t * z;
      u.head(f.q) -= t * r;
      u_new += t;
      if (t == t2) {
        f.Add(d);
        u(f.q - 1) = u_new;
        active.push_back(p);
        is_active[static_cast<std::size_t>(p)] = true;
        break;
      }
      // Constraint k leaves the active set; p is tried again from there.
      is_active[static_cast<std::size_t>(active[static_cast<std::size_t>(k)])] = false;
      active.erase(active.begin() + k);
      for (int j = k; j < f.q - 1; ++j) u(j) = u(j + 1);
      u(f.q - 1) = 0.0;
      f.Drop(k);
      s_p = normal.dot(x) - qp.bI(p);
      if (capped(++out.iterations)) {
        out.status = DenseStatus::kIterationLimit;
        out.x = x;
        return out;
      }
    }
  }
  // The iterates gather rounding error along the active constraints (on
  // badly scaled problems, a part per 10^7): one correction in G's metric,
  // dx = J1 R^-T (b - N' x), puts x back on them.
  VectorXd residual(f.q);
  for (int j = 0; j < f.q; ++j) {
    const int index = active[static_cast<std::size_t>(j)];
    residual(j) = index < 0 ? qp.bE(-1 - index) - qp.CE.col(-1 - index).dot(x) : qp.bI(index) - qp.CI.col(index).dot(x);
  }
  if (f.q > 0) {
    const VectorXd y = f.R.topLeftCorner(f.q, f.q).transpose().triangularView<Eigen::Lower>().solve(residual);
    x += f.J.leftCols(f.q) * y;
  }
  out.status = DenseStatus::kOptimal;
  out.x = x;
  return out;
}

}  // namespace tandem::control::qp_detail
