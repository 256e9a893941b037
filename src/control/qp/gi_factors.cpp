#include "control/qp/gi_factors.h"

#include <Eigen/Householder>
#include <Eigen/Jacobi>
#include <Eigen/QR>

#include <cmath>

namespace tandem::control::qp_detail {

using Eigen::MatrixXd;
using Eigen::VectorXd;

bool Metric::Factorise(const Eigen::SparseMatrix<double>& g) {
  const auto n = static_cast<int>(g.cols());
  diagonal_ = VectorXd::Zero(n);
  coupled_.clear();
  position_.assign(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i) {
    bool alone = true;  // G is symmetric: its column is its row
    double diagonal = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator e(g, i); e; ++e) {
      if (e.row() == i) {
        diagonal = e.value();
      } else if (e.value() != 0.0) {
        alone = false;
      }
    }
    if (!alone) {
      position_[static_cast<std::size_t>(i)] = static_cast<int>(coupled_.size());
      coupled_.push_back(i);
    } else if (diagonal > 0.0) {
      diagonal_(i) = 1.0 / std::sqrt(diagonal);
    } else {
      return false;
    }
  }
  const auto c = static_cast<Eigen::Index>(coupled_.size());
  gather_.resize(c);
  product_.resize(c);
  if (c == 0) return true;
  MatrixXd block = MatrixXd::Zero(c, c);
  for (const int column : coupled_) {
    for (Eigen::SparseMatrix<double>::InnerIterator e(g, column); e; ++e) {
      block(position_[static_cast<std::size_t>(e.row())], position_[static_cast<std::size_t>(column)]) = e.value();
    }
  }
  const Eigen::LLT<MatrixXd> cholesky(block);
  if (cholesky.info() != Eigen::Success) return false;
  block_ = cholesky.matrixU().solve(MatrixXd::Identity(c, c));
  return true;
}

void Metric::TransposeTimes(const NormalView& x, VectorXd& out) {
  out.setZero(n());
  bool coupled = false;
  if (!coupled_.empty()) gather_.setZero();
  for (int i = 0; i < x.size; ++i) {
    const int p = position_[static_cast<std::size_t>(x.index[i])];
    if (p < 0) {
      out(x.index[i]) = diagonal_(x.index[i]) * x.value[i];
    } else {
      gather_(p) = x.value[i];
      coupled = true;
    }
  }
  if (coupled) ScatterCoupled(true, out);
}

void Metric::TransposeTimes(const VectorXd& x, VectorXd& out) { Apply(x, true, out); }

void Metric::Times(const VectorXd& y, VectorXd& out) { Apply(y, false, out); }

void Metric::Apply(const VectorXd& x, bool transpose, VectorXd& out) {
  out = diagonal_.cwiseProduct(x);
  if (coupled_.empty()) return;
  for (std::size_t a = 0; a < coupled_.size(); ++a) gather_(static_cast<Eigen::Index>(a)) = x(coupled_[a]);
  ScatterCoupled(transpose, out);
}

void Metric::ScatterCoupled(bool transpose, VectorXd& out) {
  if (transpose) {
    product_.noalias() = block_.triangularView<Eigen::Upper>().transpose() * gather_;
  } else {
    product_.noalias() = block_.triangularView<Eigen::Upper>() * gather_;
  }
  for (std::size_t a = 0; a < coupled_.size(); ++a) out(coupled_[a]) = product_(static_cast<Eigen::Index>(a));
}

namespace {

// The whole Q is kept above 3/5 of n active, Q1 alone below 2/5 (between,
// whichever was kept before): the range space costs about 4 n q per
// operation, the whole Q n^2 + 3 n (n - q). Below kWholeFrom variables
// both are cheap, and completing Q costs more than it saves (the soft
// re-solve at H = 5, about 30 variables: 0.117 ms with Q1 alone, 0.133 with
// the switch).
constexpr int kWholeFrom = 100;
bool WantsWhole(int q, int n) { return n >= kWholeFrom && 5 * q > 3 * n; }
bool WantsRange(int q, int n) { return 5 * q < 2 * n; }

}  // namespace

bool Factors::Factorise(const Eigen::SparseMatrix<double>& g) {
  if (!metric_.Factorise(g)) return false;
  const int size = n();
  // Not zeroed: only the first q columns are ever read, each written first
  // (a memset of both would cost 0.8 MB per solve at H = 20), until Complete
  // writes the rest of Q.
  q_matrix_.resize(size, size);
  r_.resize(size, size);
  image_.resize(size);
  rest_.resize(size);
  d1_.resize(size);
  correction_.resize(size);
  d_.resize(size);
  workspace_.assign(static_cast<std::size_t>(size), 0.0);
  q_ = 0;
  whole_ = false;
  return true;
}

void Factors::Split() {
  if (whole_) {
    d_.noalias() = q_matrix_.transpose() * image_;
    d1_.head(q_) = d_.head(q_);
    rest_.noalias() = q_matrix_.rightCols(n() - q_) * d_.tail(n() - q_);
    return;
  }
  rest_ = image_;
  if (q_ == 0) return;
  const auto q1 = q_matrix_.leftCols(q_);
  d1_.head(q_).noalias() = q1.transpose() * rest_;
  rest_.noalias() -= q1 * d1_.head(q_);
  correction_.head(q_).noalias() = q1.transpose() * rest_;
  rest_.noalias() -= q1 * correction_.head(q_);
  d1_.head(q_) += correction_.head(q_);
}

void Factors::DualStep(VectorXd& r) const {
  r.head(q_) = r_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solve(d1_.head(q_));
}

void Factors::Add() {
  r_.col(q_).head(q_) = d1_.head(q_);
  if (whole_) {
    // One reflection of Q2 makes d2 a multiple of its first unit vector.
    const int m = n() - q_;
    double tau = 0.0;
    double beta = d_(q_);
    if (m > 1) {
      auto tail = d_.tail(m);
      tail.makeHouseholderInPlace(tau, beta);
      q_matrix_.rightCols(m).applyHouseholderOnTheRight(tail.tail(m - 1), tau, workspace_.data());
    }
    r_(q_, q_) = beta;
  } else {
    const double length = rest_.norm();
    q_matrix_.col(q_) = rest_ / length;
    r_(q_, q_) = length;
  }
  ++q_;
  if (!whole_ && WantsWhole(q_, n())) Complete();
}

void Factors::Complete() {
  const Eigen::HouseholderQR<MatrixXd> qr(q_matrix_.leftCols(q_));
  const MatrixXd whole = qr.householderQ();
  // Its first q columns are Q1 up to sign and rounding; Q1 stays as it is,
  // so R still fits it, and the rest is orthogonal to it.
  q_matrix_.rightCols(n() - q_) = whole.rightCols(n() - q_);
  whole_ = true;
}

void Factors::Drop(int k) {
  for (int col = k; col < q_ - 1; ++col) r_.col(col).head(col + 2) = r_.col(col + 1).head(col + 2);
  for (int j = k; j < q_ - 1; ++j) {
    Eigen::JacobiRotation<double> rotation;
    double diagonal = 0.0;
    rotation.makeGivens(r_(j, j), r_(j + 1, j), &diagonal);
    r_.middleCols(j, q_ - 1 - j).applyOnTheLeft(j, j + 1, rotation.adjoint());
    r_(j, j) = diagonal;
    r_(j + 1, j) = 0.0;
    q_matrix_.applyOnTheRight(j, j + 1, rotation);
  }
  --q_;
  // The dropped direction is Q2's now: kept with the whole Q, forgotten
  // with Q1 alone.
  if (whole_ && WantsRange(q_, n())) whole_ = false;
}

void Factors::Correction(const VectorXd& residual, VectorXd& dx) {
  const VectorXd y = r_.topLeftCorner(q_, q_).transpose().triangularView<Eigen::Lower>().solve(residual);
  rest_.noalias() = q_matrix_.leftCols(q_) * y;
  metric_.Times(rest_, dx);
}

void Factors::UnconstrainedMinimum(const VectorXd& a, VectorXd& x) {
  metric_.TransposeTimes(a, image_);
  metric_.Times(image_, x);
  x = -x;
}

}  // namespace tandem::control::qp_detail
