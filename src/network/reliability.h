#pragma once

#include <optional>

#include <Eigen/Dense>

#include "network/dtmc.h"

namespace tandem::network {

// P(all r consecutive attempts fail) when the first is made in a state drawn
// from `distribution` (docs/method.md 1.3):  pi_k D (P D)^(r-1) 1,
// D = diag(1 - success probability per state).
double AllAttemptsFailProbability(const Dtmc& chain, const Eigen::RowVectorXd& distribution, int attempts);

// r_k: the smallest r >= 1 such that at least one of r consecutive attempts
// succeeds with probability >= phi, or nothing if no r <= max_attempts does
// (the link is unusable from this step).
std::optional<int> Repetitions(const Dtmc& chain, const Eigen::RowVectorXd& distribution, double phi, int max_attempts);

}  // namespace tandem::network
