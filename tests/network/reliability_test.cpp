#include "network/reliability.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"

namespace tandem::network {
namespace {

// For independent attempts, r = ceil(log(1 - phi) / log(1 - p)).
TEST(Repetitions, MatchTheClosedFormForAnIidChannel) {
  for (double p : {0.3, 0.5, 0.8, 0.95, 0.999}) {
    for (double phi : {0.9, 0.99, 0.999}) {
      const Dtmc chain = IndependentChannel(p);
      const auto r = Repetitions(chain, Eigen::RowVectorXd::Ones(1), phi, 100);
      ASSERT_TRUE(r.has_value());
      const int expected = static_cast<int>(std::ceil(std::log(1.0 - phi) / std::log(1.0 - p) - 1e-12));
      EXPECT_EQ(*r, std::max(1, expected)) << "p = " << p << ", phi = " << phi;
    }
  }
}

TEST(Repetitions, NothingWhenNoNumberOfAttemptsWithinTheLimitSuffices) {
  const Dtmc dead = IndependentChannel(0.0);
  EXPECT_FALSE(Repetitions(dead, Eigen::RowVectorXd::Ones(1), 0.99, 50).has_value());
  const Dtmc weak = IndependentChannel(0.1);
  EXPECT_FALSE(Repetitions(weak, Eigen::RowVectorXd::Ones(1), 0.99, 5).has_value());
}

// Monte Carlo of a Gilbert-Elliott chain, simulated attempt by attempt from a
// known state, against pi D (P D)^(r-1) 1.
TEST(Repetitions, MatchAMonteCarloEstimateForAGilbertElliottChain) {
  const Dtmc chain = GilbertElliott(0.9, 0.2, 0.1, 0.3);
  Rng rng = MakeRng(5, RngStream::kTest);
  constexpr int kTrials = 200000;
  for (int start_state : {0, 1}) {
    Eigen::RowVectorXd pi = Eigen::RowVectorXd::Zero(2);
    pi(start_state) = 1.0;
    for (int attempts : {1, 2, 4, 8}) {
      int all_failed = 0;
      for (int trial = 0; trial < kTrials; ++trial) {
        int state = start_state;
        bool failed = true;
        for (int a = 0; a < attempts && failed; ++a) {
          failed = !rng.Bernoulli(chain.success_probability(state));
          const double stay = chain.transition(state, state);
          if (!rng.Bernoulli(stay)) state = 1 - state;
        }
        all_failed += failed ? 1 : 0;
      }
      const double estimate = static_cast<double>(all_failed) / kTrials;
      const double exact = AllAttemptsFailProbability(chain, pi, attempts);
      // Five standard errors of a binomial proportion.
      const double tolerance = 5.0 * std::sqrt(std::max(exact * (1.0 - exact), 1e-6) / kTrials);
      EXPECT_NEAR(estimate, exact, tolerance) << "state " << start_state << ", " << attempts << " attempts";
    }
  }
}

TEST(Repetitions, ABadStateNeedsMoreAttemptsThanAGoodOne) {
  const Dtmc chain = GilbertElliott(0.95, 0.3, 0.05, 0.2);
  const auto good = Repetitions(chain, Eigen::RowVector2d(1.0, 0.0), 0.99, 50);
  const auto bad = Repetitions(chain, Eigen::RowVector2d(0.0, 1.0), 0.99, 50);
  ASSERT_TRUE(good && bad);
  EXPECT_LT(*good, *bad);
  // The attempts are not independent: from the good state the chain may fall
  // into the bad one, so two failures are likelier than for i.i.d. attempts
  // at the good state's probability; from the bad state it may recover, so
  // they are less likely than at the bad state's.
  EXPECT_GT(AllAttemptsFailProbability(chain, Eigen::RowVector2d(1.0, 0.0), 2), 0.05 * 0.05);
  EXPECT_LT(AllAttemptsFailProbability(chain, Eigen::RowVector2d(0.0, 1.0), 2), 0.7 * 0.7);
  EXPECT_NEAR(AllAttemptsFailProbability(chain, Eigen::RowVector2d(1.0, 0.0), 2), 0.05 * (0.95 * 0.05 + 0.05 * 0.7),
              1e-15);
}

TEST(Dtmc, PredictsTowardsTheStationaryDistribution) {
  const Dtmc chain = GilbertElliott(0.95, 0.3, 0.05, 0.2);
  const Eigen::RowVectorXd stationary = StationaryDistribution(chain);
  EXPECT_NEAR(stationary(0), 0.2 / 0.25, 1e-12);
  const Eigen::RowVectorXd later = PredictDistribution(chain, Eigen::RowVector2d(0.0, 1.0), 200);
  EXPECT_NEAR(later(0), stationary(0), 1e-9);
}

TEST(Dtmc, RejectsARowThatDoesNotSumToOne) {
  Dtmc chain = GilbertElliott(0.9, 0.2, 0.1, 0.3);
  chain.transition(0, 0) = 0.5;
  EXPECT_THROW(CheckDtmc(chain), std::invalid_argument);
}

}  // namespace
}  // namespace tandem::network
