#include "network/reliability.h"

#include <stdexcept>
#include <string>

namespace tandem::network {

double AllAttemptsFailProbability(const Dtmc& chain, const Eigen::RowVectorXd& distribution, int attempts) {
  if (attempts < 1) throw std::invalid_argument("attempts: expected >= 1, got " + std::to_string(attempts));
  const Eigen::VectorXd fail = Eigen::VectorXd::Ones(chain.states()) - chain.success_probability;
  // Row vector of P(state, every attempt so far failed), advanced one attempt at a time.
  Eigen::RowVectorXd alive = distribution.cwiseProduct(fail.transpose());
  for (int r = 1; r < attempts; ++r) alive = (alive * chain.transition).cwiseProduct(fail.transpose());
  return alive.sum();
}

std::optional<int> Repetitions(const Dtmc& chain, const Eigen::RowVectorXd& distribution, double phi,
                               int max_attempts) {
  const Eigen::VectorXd fail = Eigen::VectorXd::Ones(chain.states()) - chain.success_probability;
  Eigen::RowVectorXd alive = distribution.cwiseProduct(fail.transpose());
  for (int r = 1; r <= max_attempts; ++r) {
    if (1.0 - alive.sum() >= phi) return r;
    alive = (alive * chain.transition).cwiseProduct(fail.transpose());
  }
  return std::nullopt;
}

}  // namespace tandem::network
