#pragma once

#include <Eigen/Dense>

namespace tandem::network {

// A link's channel as a discrete-time Markov chain over channel states
// (docs/method.md 1.2): a row-stochastic transition matrix and, per state, the
// probability that one transmission attempt succeeds.
struct Dtmc {
  Eigen::MatrixXd transition;           // P, n x n, rows sum to 1
  Eigen::VectorXd success_probability;  // per state, in [0, 1]

  int states() const { return static_cast<int>(success_probability.size()); }
};

// Gilbert-Elliott: state 0 is good, state 1 is bad.
Dtmc GilbertElliott(double p_success_good, double p_success_bad, double p_good_to_bad, double p_bad_to_good);
// One state: independent attempts with a fixed success probability.
Dtmc IndependentChannel(double p_success);

// The same chain with every state's success probability multiplied by
// `factor` (a path-loss factor in [0, 1]).
Dtmc ScaleSuccess(const Dtmc& chain, double factor);

// pi_{k+l} = pi_k P^l for a row distribution pi_k.
Eigen::RowVectorXd PredictDistribution(const Dtmc& chain, const Eigen::RowVectorXd& distribution, int steps_ahead);

// The stationary distribution (the left eigenvector of P for eigenvalue 1).
Eigen::RowVectorXd StationaryDistribution(const Dtmc& chain);

// Throws std::invalid_argument with "expected ..., got ..." unless the chain
// is square, row-stochastic and its probabilities are in [0, 1].
void CheckDtmc(const Dtmc& chain);

}  // namespace tandem::network
