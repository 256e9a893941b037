#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <vector>

// The factors of Goldfarb and Idnani's method (goldfarb_idnani.h). With
// G = L L' and J0 = L^-T (J0 J0' = G^-1), the method's J is J0 Q for an
// orthogonal Q whose first q columns Q1 span J0' N, N the active normals,
// and J0' N = Q1 R with R upper triangular. J0 is kept block by block.
// While few constraints are active, only Q1 is kept (the range space): an
// operation costs about 4 n q, and in the DMPC's problems q stays far
// below n (about 40 active of 230 variables at H = 20). Where most are
// active (the soft re-solves at H = 20: 200 of 270), the whole Q is kept
// instead, and an operation costs about n^2 + 3 n (n - q): the factors
// complete Q1 to the whole Q once q passes 3/5 of n (in problems of 100
// variables or more), and go back to Q1 alone below 2/5. Internal to
// control/qp.
namespace tandem::control::qp_detail {

// A constraint normal, sparse, without a copy: a column of CI or a facet.
struct NormalView {
  const int* index;
  const double* value;
  int size;

  double Dot(const Eigen::VectorXd& x) const {
    double sum = 0.0;
    for (int i = 0; i < size; ++i) sum += value[i] * x(index[i]);
    return sum;
  }
};

// J0 = L^-T in block form. A variable whose row of G holds only its
// diagonal (the DMPC's K and box variables) gets 1 / sqrt(G_ii); the
// coupled rest (the plan v, a dense block) is factorised alone.
class Metric {
 public:
  // False when G (symmetric, both triangles) is not positive definite.
  bool Factorise(const Eigen::SparseMatrix<double>& g);
  int n() const { return static_cast<int>(diagonal_.size()); }

  // out = J0' x.
  void TransposeTimes(const NormalView& x, Eigen::VectorXd& out);
  void TransposeTimes(const Eigen::VectorXd& x, Eigen::VectorXd& out);
  // out = J0 y.
  void Times(const Eigen::VectorXd& y, Eigen::VectorXd& out);

 private:
  // out = J0 x or J0' x for a dense x.
  void Apply(const Eigen::VectorXd& x, bool transpose, Eigen::VectorXd& out);
  // out's coupled entries: the block's U^-1 (or its transpose) times gather_.
  void ScatterCoupled(bool transpose, Eigen::VectorXd& out);

  Eigen::VectorXd diagonal_;          // 0 where the variable is coupled
  std::vector<int> coupled_;          // the coupled variables, in order
  std::vector<int> position_;         // variable -> index in coupled_, or -1
  Eigen::MatrixXd block_;             // U^-1 for the coupled block's U'U
  Eigen::VectorXd gather_, product_;  // work
};

class Factors {
 public:
  // False when G is not positive definite.
  bool Factorise(const Eigen::SparseMatrix<double>& g);
  int n() const { return metric_.n(); }
  int q() const { return q_; }

  // Splits the image d = J' np of a constraint normal np into d1 (its first
  // q entries, R's new column if np is added) and the rest d2, kept as the
  // vector J0' np - Q1 d1 = Q2 d2: by Gram-Schmidt twice ("twice is
  // enough") while only Q1 is kept, as Q' J0' np with the whole Q.
  template <typename Normal>
  void Project(const Normal& normal) {
    metric_.TransposeTimes(normal, image_);
    Split();
  }
  // |d|^2 and |d2|^2.
  double ImageSquaredNorm() const { return image_.squaredNorm(); }
  // The primal step direction z = J2 d2 = J0 (J0' np - Q1 d1).
  void PrimalStep(Eigen::VectorXd& z) { metric_.Times(rest_, z); }
  // The dual step direction r = R^-1 d1 (its first q entries).
  void DualStep(Eigen::VectorXd& r) const;
  // Adds the constraint projected last: Q1 gains d2's direction, R the
  // column [d1; |d2|] (with the whole Q, by a Householder reflection of Q2).
  void Add();
  // Drops active constraint k: R loses column k, and Givens rotations of
  // its rows (and of Q's columns) make it triangular again.
  void Drop(int k);
  // dx = J1 R^-T residual: the correction in G's metric that moves x onto
  // the active constraints by `residual` each.
  void Correction(const Eigen::VectorXd& residual, Eigen::VectorXd& dx);
  // x = -G^-1 a = -J0 J0' a.
  void UnconstrainedMinimum(const Eigen::VectorXd& a, Eigen::VectorXd& x);

 private:
  void Split();
  // Q1 completed to the whole orthogonal Q (a Householder QR of Q1).
  void Complete();

  Metric metric_;
  Eigen::MatrixXd q_matrix_;  // n x n: Q1 in the first q columns; all of Q when whole_
  Eigen::MatrixXd r_;         // n x n capacity: the upper triangle of the first q columns is R
  int q_{0};
  bool whole_{false};
  Eigen::VectorXd image_, rest_, d1_, correction_, d_;  // work
  std::vector<double> workspace_;                       // of the Householder reflections
};

}  // namespace tandem::control::qp_detail
