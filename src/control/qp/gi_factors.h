#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <vector>

// The factors of Goldfarb and Idnani's method (goldfarb_idnani.h), kept in
// the range space of the active constraints. With G = L L' and J0 = L^-T
// (J0 J0' = G^-1), the method's J is J0 Q for an orthogonal Q whose first q
// columns Q1 span J0' N, N the active normals, and J0' N = Q1 R with R upper
// triangular. Only J0 (block by block), Q1 and R are stored: an operation
// costs n q, not n^2 as with the whole J, and q stays far below n in the
// DMPC's problems (about 40 active of 230 variables at H = 20).
// Internal to control/qp.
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
  Eigen::VectorXd diagonal_;           // 0 where the variable is coupled
  std::vector<int> coupled_;           // the coupled variables, in order
  std::vector<int> position_;          // variable -> index in coupled_, or -1
  Eigen::MatrixXd block_;              // U^-1 for the coupled block's U'U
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
  // vector J0' np - Q1 d1 (Gram-Schmidt twice: "twice is enough").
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
  // column [d1; |d2|].
  void Add();
  // Drops active constraint k: R loses column k, and Givens rotations of
  // its rows (and of Q1's columns) make it triangular again.
  void Drop(int k);
  // dx = J1 R^-T residual: the correction in G's metric that moves x onto
  // the active constraints by `residual` each.
  void Correction(const Eigen::VectorXd& residual, Eigen::VectorXd& dx);
  // x = -G^-1 a = -J0 J0' a.
  void UnconstrainedMinimum(const Eigen::VectorXd& a, Eigen::VectorXd& x);

 private:
  void Split();

  Metric metric_;
  Eigen::MatrixXd q1_;  // n x n capacity: the first q columns are Q1
  Eigen::MatrixXd r_;   // n x n capacity: the upper triangle of the first q columns is R
  int q_{0};
  Eigen::VectorXd image_, rest_, d1_, correction_;  // work
};

}  // namespace tandem::control::qp_detail
