// The range-space factors of the dense solver (control/qp/gi_factors.h),
// checked through what the method asks of them, in both forms (Q1 alone,
// and the whole Q past 3/5 of n active, from 100 variables): on a metric with a coupled
// block and a diagonal rest, as the DMPC's, after adds and drops in any
// order, the primal step stays in the null space of the active normals and
// reduces the new one's slack at the rate |d2|^2, the dual step solves
// N r = G z' for the part of the new normal in their span, and the
// correction lands on the active constraints.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <algorithm>
#include <vector>

#include "control/qp/gi_factors.h"
#include "core/rng.h"

namespace tandem::control::qp_detail {
namespace {

constexpr int kN = 12;
constexpr int kCoupled = 4;  // variables 0..3 form a dense block, the rest is diagonal

Eigen::SparseMatrix<double> Metric(Rng& rng, int n = kN) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(kCoupled, kCoupled);
  for (int i = 0; i < kCoupled; ++i) {
    for (int j = 0; j < kCoupled; ++j) a(i, j) = rng.Uniform() - 0.5;
  }
  const Eigen::MatrixXd block = a * a.transpose() + Eigen::MatrixXd::Identity(kCoupled, kCoupled);
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < kCoupled; ++i) {
    for (int j = 0; j < kCoupled; ++j) entries.emplace_back(i, j, block(i, j));
  }
  for (int i = kCoupled; i < n; ++i) entries.emplace_back(i, i, 0.5 + rng.Uniform());
  Eigen::SparseMatrix<double> g(n, n);
  g.setFromTriplets(entries.begin(), entries.end());
  return g;
}

Eigen::VectorXd RandomNormal(Rng& rng, int n) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = rng.Uniform() < 0.5 ? 0.0 : rng.Uniform() - 0.5;
  v(static_cast<int>(rng.Uniform() * n)) += 1.0;  // never all zero
  return v;
}

// `ops` random adds and drops (a drop with `drop_chance`, and always when
// all but one are active) on an n-variable metric, checking every step.
// Returns the largest number active at once.
int CheckAddsAndDrops(Rng& rng, int n, int ops, double drop_chance) {
  const Eigen::SparseMatrix<double> g = Metric(rng, n);
  const Eigen::MatrixXd dense_g = Eigen::MatrixXd(g);
  Factors f;
  EXPECT_TRUE(f.Factorise(g));
  std::vector<Eigen::VectorXd> active;
  Eigen::VectorXd z(n), r(n), dx(n);
  int most = 0;
  for (int op = 0; op < ops; ++op) {
    const Eigen::VectorXd np = RandomNormal(rng, n);
    f.Project(np);
    f.PrimalStep(z);
    f.DualStep(r);
    for (const auto& normal : active) EXPECT_NEAR(normal.dot(z), 0.0, 1e-10) << "n " << n << ", op " << op;
    // G z = np - N r: the step and the multipliers' change split np.
    Eigen::VectorXd rest = np;
    for (int j = 0; j < f.q(); ++j) rest -= r(j) * active[static_cast<std::size_t>(j)];
    EXPECT_LT((dense_g * z - rest).norm(), 1e-9 * (1.0 + np.norm())) << "n " << n << ", op " << op;
    EXPECT_GE(np.dot(z), -1e-12);
    const bool drop = f.q() > 0 && (f.q() == n - 1 || rng.Uniform() < drop_chance);
    if (drop) {
      const int k = static_cast<int>(rng.Uniform() * f.q());
      f.Drop(k);
      active.erase(active.begin() + k);
    } else if (np.dot(z) > 1e-8 * np.squaredNorm()) {
      f.Add();
      active.push_back(np);
    }
    EXPECT_EQ(f.q(), static_cast<int>(active.size()));
    most = std::max(most, f.q());
    if (f.q() == 0) continue;
    Eigen::VectorXd residual(f.q());
    for (int j = 0; j < f.q(); ++j) residual(j) = rng.Uniform() - 0.5;
    f.Correction(residual, dx);
    for (int j = 0; j < f.q(); ++j) {
      EXPECT_NEAR(active[static_cast<std::size_t>(j)].dot(dx), residual(j), 1e-9) << "n " << n << ", op " << op;
    }
  }
  return most;
}

TEST(GiFactors, StepsStayConsistentWithTheActiveNormalsThroughAddsAndDrops) {
  Rng rng = MakeRng(11, RngStream::kTest);
  for (int trial = 0; trial < 20; ++trial) CheckAddsAndDrops(rng, kN, 30, 0.35);
}

TEST(GiFactors, TheWholeQServesAsWellWhereMostConstraintsAreActive) {
  Rng rng = MakeRng(13, RngStream::kTest);
  for (int trial = 0; trial < 3; ++trial) {
    constexpr int kLarge = 120;  // past the 100 variables from which the whole Q may be kept
    const int most = CheckAddsAndDrops(rng, kLarge, 260, 0.3);
    EXPECT_GT(5 * most, 3 * kLarge) << "the factors went past 3/5 active, to the whole Q";
  }
}

TEST(GiFactors, TheUnconstrainedMinimumSolvesGxEqualsMinusA) {
  Rng rng = MakeRng(12, RngStream::kTest);
  const Eigen::SparseMatrix<double> g = Metric(rng);
  Factors f;
  ASSERT_TRUE(f.Factorise(g));
  Eigen::VectorXd a(kN), x(kN);
  for (int i = 0; i < kN; ++i) a(i) = rng.Uniform() - 0.5;
  f.UnconstrainedMinimum(a, x);
  EXPECT_LT((Eigen::MatrixXd(g) * x + a).norm(), 1e-12);
}

TEST(GiFactors, AMetricThatIsNotPositiveDefiniteIsRefused) {
  std::vector<Eigen::Triplet<double>> entries{{0, 0, 1.0}, {0, 1, 2.0}, {1, 0, 2.0}, {1, 1, 1.0}, {2, 2, 1.0}};
  Eigen::SparseMatrix<double> coupled(3, 3);
  coupled.setFromTriplets(entries.begin(), entries.end());
  Factors f;
  EXPECT_FALSE(f.Factorise(coupled)) << "the coupled block [[1, 2], [2, 1]] is indefinite";
  Eigen::SparseMatrix<double> zero_diagonal(2, 2);
  zero_diagonal.insert(0, 0) = 1.0;
  EXPECT_FALSE(f.Factorise(zero_diagonal)) << "a variable without curvature";
}

}  // namespace
}  // namespace tandem::control::qp_detail
