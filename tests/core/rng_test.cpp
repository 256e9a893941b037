#include "core/rng.h"

#include <gtest/gtest.h>

namespace tandem {
namespace {

TEST(Rng, SameSeedSameDraws) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.Uniform(), b.Uniform());
}

TEST(Rng, StreamsAreIndependentOfEachOther) {
  Rng channel = MakeRng(7, RngStream::kChannel);
  Rng traffic = MakeRng(7, RngStream::kTraffic);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) equal += channel.Uniform() == traffic.Uniform() ? 1 : 0;
  EXPECT_EQ(equal, 0);
}

TEST(Rng, UniformStaysInRangeWithTheRightMean) {
  Rng rng(3);
  double sum = 0.0;
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i) {
    const double u = rng.Uniform(-4.0, 4.0);
    ASSERT_GE(u, -4.0);
    ASSERT_LT(u, 4.0);
    sum += u;
  }
  // Standard error of the mean: 8 / sqrt(12 * 1e5) ~ 0.0073; allow 5 sigma.
  EXPECT_NEAR(sum / kDraws, 0.0, 0.037);
}

TEST(Rng, BernoulliFrequencyMatchesProbability) {
  Rng rng(11);
  int hits = 0;
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i) hits += rng.Bernoulli(0.3) ? 1 : 0;
  // sqrt(0.3 * 0.7 / 1e5) ~ 0.00145; allow 5 sigma.
  EXPECT_NEAR(static_cast<double>(hits) / kDraws, 0.3, 0.0073);
}

}  // namespace
}  // namespace tandem
