#include "control/qp/goldfarb_idnani.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "control/qp/gi_factors.h"

namespace tandem::control::qp_detail {
namespace {

using Eigen::VectorXd;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDependent = 1e-16;
constexpr double kRoundingViolation = 1e-7;

double Dot(const SparseRow& row, const VectorXd& x) {
  double sum = 0.0;
  for (const auto& [column, value] : row) sum += value * x(column);
  return sum;
}

// The state of one solve: the iterate, the active set with its
// multipliers, the factors, and work vectors that are reused.
class DualActiveSet {
 public:
  // `factors` holds G's factorisation, with nothing active yet.
  DualActiveSet(const DenseQp& qp, Factors factors, double feasibility_tolerance)
      : qp_(qp), tolerance_(feasibility_tolerance), f_(std::move(factors)) {
    const int n = f_.n();
    f_.UnconstrainedMinimum(qp.a, x_);
    u_ = VectorXd::Zero(n);
    z_.resize(n);
    r_ = VectorXd::Zero(n);
    slack_.resize(qp.CI.cols());
    is_active_.assign(static_cast<std::size_t>(qp.CI.cols()), false);
    set_aside_.assign(static_cast<std::size_t>(qp.CI.cols()), false);
    norm_row_aside_.assign(qp.norm_rows.size(), false);
    facet_work_.resize(n);
    auto length = [](const SparseRow& row) {
      double sum = 0.0;
      for (const auto& entry : row) sum += entry.second * entry.second;
      return std::sqrt(sum);
    };
    for (int i = 0; i < qp.CI.cols(); ++i) row_norm_.push_back(std::max(1e-300, qp.CI.col(i).norm()));
    // An upper bound on the length of the row's facets.
    std::vector<double> abs_length;
    for (const AbsValue& value : qp.abs_values) abs_length.push_back(length(value.s));
    for (const NormRow& row : qp.norm_rows) {
      double norm = length(row.linear);
      for (const NormTerm& term : row.terms)
        norm += std::abs(term.weight) * abs_length[static_cast<std::size_t>(term.abs)];
      norm_row_norm_.push_back(std::max(1e-300, norm));
    }
    abs_inner_.resize(qp.abs_values.size());
  }

  // Equalities first: each is added with a full step, and never dropped.
  // False when they contradict one another.
  bool AddEqualities() {
    for (int e = 0; e < qp_.CE.cols(); ++e) {
      const VectorXd normal = qp_.CE.col(e);
      f_.Project(normal);
      f_.PrimalStep(z_);
      f_.DualStep(r_);
      const double zn = z_.dot(normal);
      if (std::abs(zn) <= kDependent * f_.ImageSquaredNorm()) {
        // Dependent on those before: consistent, or the problem is infeasible.
        if (std::abs(normal.dot(x_) - qp_.bE(e)) > tolerance_) return false;
        continue;
      }
      const double t = (qp_.bE(e) - normal.dot(x_)) / zn;
      x_ += t * z_;
      u_.head(f_.q()) -= t * r_.head(f_.q());
      f_.Add();
      u_(f_.q() - 1) = t;
      active_.push_back(-1 - e);
    }
    return true;
  }

  // The inactive inequality most violated per unit length of its normal
  // (2 to 3 times fewer iterations than the most violated outright on the
  // DMPC's H = 20 problems), with its slack; -1 when none is. A violated
  // norm row gives its most violated facet, made here: an active facet
  // holds with equality, so that one is never among them.
  int MostViolated(double& worst) {
    slack_.noalias() = qp_.CI.transpose() * x_;
    slack_ -= qp_.bI;
    int p = -1;
    double best = 0.0;
    worst = 0.0;
    for (int i = 0; i < slack_.size(); ++i) {
      const auto at = static_cast<std::size_t>(i);
      if (is_active_[at] || set_aside_[at] || slack_(i) >= -tolerance_) continue;
      const double score = slack_(i) / row_norm_[at];
      if (score < best) {
        best = score;
        worst = slack_(i);
        p = i;
      }
    }
    int row = -1;
    for (std::size_t t = 0; t < qp_.abs_values.size(); ++t)
      abs_inner_[t] = Dot(qp_.abs_values[t].s, x_) - qp_.abs_values[t].c;
    for (std::size_t i = 0; i < qp_.norm_rows.size(); ++i) {
      if (norm_row_aside_[i]) continue;
      const double row_slack = NormRowSlack(qp_.norm_rows[i]);
      if (row_slack >= -tolerance_) continue;
      const double score = row_slack / norm_row_norm_[i];
      if (score < best) {
        best = score;
        worst = row_slack;
        row = static_cast<int>(i);
      }
    }
    return row < 0 ? p : AddFacet(row);
  }

  enum class Outcome { kAdded, kSetAside, kInfeasible, kCapped };

  // Makes inequality p (violated by s_p) active, dropping the active
  // inequalities whose multipliers would turn negative on the way.
  // `drop_allowed` is asked before each drop (the caps).
  template <typename DropAllowed>
  Outcome Enforce(int p, double s_p, DropAllowed drop_allowed) {
    const NormalView normal = Normal(p);
    const double bound = Bound(p);
    double u_new = 0.0;
    while (true) {
      f_.Project(normal);
      f_.PrimalStep(z_);
      f_.DualStep(r_);
      // Partial step: the largest the active inequalities' multipliers allow.
      double t1 = kInf;
      int k = -1;
      for (int j = 0; j < f_.q(); ++j) {
        if (active_[static_cast<std::size_t>(j)] < 0 || r_(j) <= 0.0) continue;
        const double ratio = u_(j) / r_(j);
        if (ratio < t1) {
          t1 = ratio;
          k = j;
        }
      }
      // Full step: what makes constraint p hold with equality.
      // z' np = |d2|^2: p lies in the span of the active normals when d2
      // vanishes against d (then only the dual step is taken). A looser test
      // (1e-14) took 23 of 503 recorded DMPC problems off the optimum.
      const double zn = normal.Dot(z_);
      const double t2 = zn > kDependent * f_.ImageSquaredNorm() ? -s_p / zn : kInf;
      if (t1 == kInf && t2 == kInf) {
        // p depends on the active constraints and no multiplier can give
        // way. A violation at rounding level (the DMPC's duplicate rows, at
        // 1e-8) is accepted and p set aside; a real one proves infeasibility.
        if (-s_p <= kRoundingViolation * (1.0 + std::abs(bound))) {
          set_aside_[static_cast<std::size_t>(p)] = true;
          if (p >= qp_.CI.cols()) norm_row_aside_[static_cast<std::size_t>(facet_row_[FacetIndex(p)])] = true;
          return Outcome::kSetAside;
        }
        return Outcome::kInfeasible;
      }
      const double t = std::min(t1, t2);
      if (t2 < kInf) x_ += t * z_;
      u_.head(f_.q()) -= t * r_.head(f_.q());
      u_new += t;
      if (t == t2) {
        f_.Add();
        u_(f_.q() - 1) = u_new;
        active_.push_back(p);
        is_active_[static_cast<std::size_t>(p)] = true;
        return Outcome::kAdded;
      }
      // Constraint k leaves the active set; p is tried again from there.
      is_active_[static_cast<std::size_t>(active_[static_cast<std::size_t>(k)])] = false;
      active_.erase(active_.begin() + k);
      for (int j = k; j < f_.q() - 1; ++j) u_(j) = u_(j + 1);
      u_(f_.q() - 1) = 0.0;
      f_.Drop(k);
      s_p = normal.Dot(x_) - bound;
      if (!drop_allowed()) return Outcome::kCapped;
    }
  }

  // The iterates gather rounding error along the active constraints (on
  // badly scaled problems, a part per 10^7): one correction in G's metric,
  // dx = J1 R^-T (b - N' x), puts x back on them.
  void Polish() {
    if (f_.q() == 0) return;
    VectorXd residual(f_.q());
    for (int j = 0; j < f_.q(); ++j) {
      const int index = active_[static_cast<std::size_t>(j)];
      residual(j) =
          index < 0 ? qp_.bE(-1 - index) - qp_.CE.col(-1 - index).dot(x_) : Bound(index) - Normal(index).Dot(x_);
    }
    f_.Correction(residual, z_);
    x_ += z_;
  }

  const VectorXd& x() const { return x_; }

 private:
  // Inequalities are CI's columns, then the facets made so far.
  std::size_t FacetIndex(int p) const { return static_cast<std::size_t>(p - qp_.CI.cols()); }
  NormalView Normal(int p) const {
    if (p < qp_.CI.cols()) {
      const int begin = qp_.CI.outerIndexPtr()[p];
      return {qp_.CI.innerIndexPtr() + begin, qp_.CI.valuePtr() + begin, qp_.CI.outerIndexPtr()[p + 1] - begin};
    }
    const std::size_t f = FacetIndex(p);
    const auto begin = static_cast<std::size_t>(facet_start_[f]);
    return {facet_index_.data() + begin, facet_value_.data() + begin, facet_start_[f + 1] - facet_start_[f]};
  }
  double Bound(int p) const { return p < qp_.CI.cols() ? qp_.bI(p) : facet_bound_[FacetIndex(p)]; }

  // upper - linear'x - sum weight |s'x - c|, with s'x - c from abs_inner_:
  // negative when violated.
  double NormRowSlack(const NormRow& row) const {
    double value = Dot(row.linear, x_);
    for (const NormTerm& term : row.terms)
      value += term.weight * std::abs(abs_inner_[static_cast<std::size_t>(term.abs)]);
    return row.upper - value;
  }

  // The facet of norm row `row` that the signs at x pick, as an inequality
  // -(linear + sum weight sign s)'x >= -(upper + sum weight sign c).
  int AddFacet(int row) {
    const NormRow& norm = qp_.norm_rows[static_cast<std::size_t>(row)];
    facet_work_.setZero();
    for (const auto& [column, value] : norm.linear) facet_work_(column) -= value;
    double bound = -norm.upper;
    for (const NormTerm& term : norm.terms) {
      const auto t = static_cast<std::size_t>(term.abs);
      const AbsValue& abs = qp_.abs_values[t];
      const double sign = abs_inner_[t] < 0.0 ? -1.0 : 1.0;
      for (const auto& [column, value] : abs.s) facet_work_(column) -= sign * term.weight * value;
      bound -= sign * term.weight * abs.c;
    }
    for (int i = 0; i < facet_work_.size(); ++i) {
      if (facet_work_(i) == 0.0) continue;
      facet_index_.push_back(i);
      facet_value_.push_back(facet_work_(i));
    }
    facet_start_.push_back(static_cast<int>(facet_index_.size()));
    facet_bound_.push_back(bound);
    facet_row_.push_back(row);
    is_active_.push_back(false);
    set_aside_.push_back(false);
    return static_cast<int>(qp_.CI.cols()) + static_cast<int>(facet_bound_.size()) - 1;
  }

  const DenseQp& qp_;
  double tolerance_;
  Factors f_;
  VectorXd x_, u_;  // the iterate; the active constraints' multipliers, in order
  VectorXd z_, r_;  // the primal and the dual step directions
  VectorXd slack_;
  std::vector<int> active_;                  // -1 - e for equality e, else the inequality's index
  std::vector<bool> is_active_, set_aside_;  // per inequality, facets included
  std::vector<bool> norm_row_aside_;
  std::vector<double> abs_inner_;  // s'x - c of each absolute value at x_
  std::vector<double> row_norm_, norm_row_norm_;
  // The facets, flat: facet f's normal is entries facet_start_[f] .. [f + 1].
  VectorXd facet_work_;
  std::vector<int> facet_start_{0};
  std::vector<int> facet_index_;
  std::vector<double> facet_value_;
  std::vector<double> facet_bound_;
  std::vector<int> facet_row_;
};

}  // namespace

DenseSolution SolveGoldfarbIdnani(const DenseQp& qp, double feasibility_tolerance, int max_iterations,
                                  double max_seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(max_seconds);
  DenseSolution out;
  auto capped = [&] { return out.iterations >= max_iterations || std::chrono::steady_clock::now() > deadline; };
  Factors factors;
  if (!factors.Factorise(qp.G)) return out;
  DualActiveSet solve(qp, std::move(factors), feasibility_tolerance);
  if (!solve.AddEqualities()) {
    out.status = DenseStatus::kInfeasible;
    return out;
  }
  for (;; ++out.iterations) {
    if (capped()) {
      out.status = DenseStatus::kIterationLimit;
      out.x = solve.x();
      return out;
    }
    double worst = 0.0;
    const int p = solve.MostViolated(worst);
    if (p < 0) break;
    const auto outcome = solve.Enforce(p, worst, [&] { return !(++out.iterations, capped()); });
    if (outcome == DualActiveSet::Outcome::kInfeasible || outcome == DualActiveSet::Outcome::kCapped) {
      out.status =
          outcome == DualActiveSet::Outcome::kInfeasible ? DenseStatus::kInfeasible : DenseStatus::kIterationLimit;
      out.x = solve.x();
      return out;
    }
  }
  solve.Polish();
  out.status = DenseStatus::kOptimal;
  out.x = solve.x();
  return out;
}

}  // namespace tandem::control::qp_detail
