#include "network/dtmc.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tandem::network {

Dtmc GilbertElliott(double p_success_good, double p_success_bad, double p_good_to_bad, double p_bad_to_good) {
  Dtmc chain;
  chain.transition.resize(2, 2);
  chain.transition << 1.0 - p_good_to_bad, p_good_to_bad, p_bad_to_good, 1.0 - p_bad_to_good;
  chain.success_probability.resize(2);
  chain.success_probability << p_success_good, p_success_bad;
  CheckDtmc(chain);
  return chain;
}

Dtmc IndependentChannel(double p_success) {
  Dtmc chain;
  chain.transition = Eigen::MatrixXd::Ones(1, 1);
  chain.success_probability = Eigen::VectorXd::Constant(1, p_success);
  CheckDtmc(chain);
  return chain;
}

Dtmc ScaleSuccess(const Dtmc& chain, double factor) {
  if (!(factor >= 0.0 && factor <= 1.0)) {
    throw std::invalid_argument("success factor: expected a value in [0, 1], got " + std::to_string(factor));
  }
  Dtmc scaled = chain;
  scaled.success_probability *= factor;
  return scaled;
}

Eigen::RowVectorXd PredictDistribution(const Dtmc& chain, const Eigen::RowVectorXd& distribution, int steps_ahead) {
  Eigen::RowVectorXd pi = distribution;
  for (int l = 0; l < steps_ahead; ++l) pi = pi * chain.transition;
  return pi;
}

Eigen::RowVectorXd StationaryDistribution(const Dtmc& chain) {
  // Solve pi (P - I) = 0 with sum(pi) = 1: replace one equation by the sum.
  const int n = chain.states();
  Eigen::MatrixXd system = (chain.transition - Eigen::MatrixXd::Identity(n, n)).transpose();
  system.row(n - 1).setOnes();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  rhs(n - 1) = 1.0;
  return system.fullPivLu().solve(rhs).transpose();
}

void CheckDtmc(const Dtmc& chain) {
  const auto n = chain.success_probability.size();
  if (chain.transition.rows() != n || chain.transition.cols() != n) {
    throw std::invalid_argument("DTMC transition matrix: expected " + std::to_string(n) + "x" + std::to_string(n) +
                                ", got " + std::to_string(chain.transition.rows()) + "x" +
                                std::to_string(chain.transition.cols()));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const double p = chain.success_probability(i);
    if (!(p >= 0.0 && p <= 1.0)) {
      throw std::invalid_argument("DTMC success probability of state " + std::to_string(i) +
                                  ": expected a value in [0, 1], got " + std::to_string(p));
    }
    if (chain.transition.row(i).minCoeff() < 0.0 || std::abs(chain.transition.row(i).sum() - 1.0) > 1e-9) {
      throw std::invalid_argument("DTMC transition row " + std::to_string(i) +
                                  ": expected non-negative entries that sum to 1, got sum " +
                                  std::to_string(chain.transition.row(i).sum()));
    }
  }
}

}  // namespace tandem::network
