#include "network/path_arrival.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "network/reliability.h"

namespace tandem::network {
namespace {

LinkForecast Iid(double p) { return {IndependentChannel(p), Eigen::RowVectorXd::Ones(1), {}, 0}; }

LinkForecast KnownState(const Dtmc& chain, int state) {
  Eigen::RowVectorXd pi = Eigen::RowVectorXd::Zero(chain.states());
  pi(state) = 1.0;
  return {chain, pi, {}, 0};
}

// Two hops over independent attempts, each step one attempt: the packet is
// held from T on iff two of the attempts at steps 0..T-1 succeeded.
TEST(PathArrival, TwoIidHopsNeedTwoSuccessesInTheFirstTSteps) {
  for (double p : {0.5, 0.9, 0.99}) {
    const auto cdf = PathArrivalCdf({Iid(p), Iid(p)}, 0, 10);
    ASSERT_EQ(cdf.size(), 11u);
    EXPECT_EQ(cdf[0], 0.0);
    EXPECT_EQ(cdf[1], 0.0);
    for (int t = 2; t <= 10; ++t) {
      const double none = std::pow(1 - p, t), one = t * p * std::pow(1 - p, t - 1);
      EXPECT_NEAR(cdf[static_cast<std::size_t>(t)], 1.0 - none - one, 1e-12) << "p " << p << ", T " << t;
    }
  }
}

// One hop: held from T on iff one of the attempts at start..T-1 succeeded.
TEST(PathArrival, OneHopIsTheComplementOfEveryAttemptFailing) {
  const Dtmc chain = GilbertElliott(0.9, 0.2, 0.1, 0.3);
  const LinkForecast link = KnownState(chain, 1);
  const auto cdf = PathArrivalCdf({link}, 2, 10);
  EXPECT_EQ(cdf[2], 0.0);
  const Eigen::RowVectorXd at_two = PredictDistribution(chain, link.distribution, 2);
  for (int t = 3; t <= 10; ++t) {
    EXPECT_NEAR(cdf[static_cast<std::size_t>(t)], 1.0 - AllAttemptsFailProbability(chain, at_two, t - 2), 1e-12);
  }
}

// The retransmissions of both hops share the deadline: two attempts per hop
// at the paper's per-hop split (sqrt(0.99) needs 2 attempts at p = 0.99)
// promise 4 steps, the path reaches 0.99 by step 3.
TEST(PathArrival, ThePathDeadlineIsEarlierThanTheSumOfPerHopRepetitions) {
  const auto per_hop = Repetitions(IndependentChannel(0.99), Eigen::RowVectorXd::Ones(1), std::sqrt(0.99), 10);
  ASSERT_EQ(per_hop, 2);
  const auto cdf = PathArrivalCdf({Iid(0.99), Iid(0.99)}, 0, 10);
  EXPECT_EQ(ArrivalQuantile(cdf, 0.99), 3);
  EXPECT_EQ(ArrivalQuantile(cdf, 0.5), 2);
  EXPECT_FALSE(ArrivalQuantile(PathArrivalCdf({Iid(0.01), Iid(0.01)}, 0, 4), 0.99).has_value());
}

// Monte Carlo of two Gilbert-Elliott links, each advanced every step whether
// it is used or not, as the channel realisation does.
TEST(PathArrival, MatchesAMonteCarloOfTwoGilbertElliottLinks) {
  const Dtmc chain = GilbertElliott(0.9, 0.3, 0.1, 0.3);
  const std::vector<LinkForecast> path = {KnownState(chain, 0), KnownState(chain, 1)};
  constexpr int kHorizon = 8;
  const auto cdf = PathArrivalCdf(path, 1, kHorizon);
  Rng rng = MakeRng(9, RngStream::kTest);
  constexpr int kTrials = 200000;
  std::vector<int> held_by(kHorizon + 1, 0);
  for (int trial = 0; trial < kTrials; ++trial) {
    int state[2] = {0, 1};
    int hop = 0;
    for (int t = 0; t < kHorizon && hop < 2; ++t) {
      if (t >= 1 && rng.Uniform() < chain.success_probability(state[hop])) ++hop;
      if (hop == 2) {
        for (int T = t + 1; T <= kHorizon; ++T) ++held_by[static_cast<std::size_t>(T)];
      }
      for (int& s : state) s = rng.Uniform() < chain.transition(s, 0) ? 0 : 1;
    }
  }
  for (int T = 0; T <= kHorizon; ++T) {
    EXPECT_NEAR(cdf[static_cast<std::size_t>(T)], held_by[static_cast<std::size_t>(T)] / double(kTrials), 4e-3)
        << "T " << T;
  }
}

// A hop waits out the steps its link's groups have no room at: with sure
// links and the downlink busy at steps 1 and 2, the packet is held from 4.
TEST(PathArrival, AHopWaitsWhereItsLinkHasNoRoom) {
  std::vector<std::vector<bool>> usable(2, std::vector<bool>(6, true));
  usable[1][1] = usable[1][2] = false;
  const auto cdf = PathArrivalCdf({Iid(1.0), Iid(1.0)}, 0, 6, usable);
  EXPECT_EQ(ArrivalQuantile(cdf, 0.99), 4);
  EXPECT_EQ(ArrivalQuantile(PathArrivalCdf({Iid(1.0), Iid(1.0)}, 0, 6), 0.99), 2);
  EXPECT_THROW(PathArrivalCdf({Iid(1.0), Iid(1.0)}, 0, 6, {usable[0]}), std::invalid_argument);
}

TEST(PathArrival, RefusesAnEmptyPath) { EXPECT_THROW(PathArrivalCdf({}, 0, 5), std::invalid_argument); }

}  // namespace
}  // namespace tandem::network
