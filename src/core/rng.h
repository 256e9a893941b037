#pragma once

#include <cstdint>
#include <random>

namespace tandem {

// Mixes a seed and a stream id into a new seed (the SplitMix64 finaliser), so
// that each consumer of randomness (the channel, a test's input sequence) has
// its own stream and adding draws to one never shifts another's.
constexpr std::uint64_t MixSeed(std::uint64_t seed, std::uint64_t stream_id) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream_id + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// A seeded random number generator, passed explicitly to whatever draws.
// There is no global RNG in Tandem. std::mt19937_64's sequence is fixed by the
// C++ standard, and the conversions below use no std:: distribution (whose
// algorithms differ between standard libraries), so a seed gives the same
// draws on every platform.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  Rng(std::uint64_t seed, std::uint64_t stream_id) : engine_(MixSeed(seed, stream_id)) {}

  // Uniform in [0, 1), from the top 53 bits of one draw.
  double Uniform() {
    constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
    return static_cast<double>(engine_() >> 11) * kTwoToMinus53;
  }
  double Uniform(double low, double high) { return low + (high - low) * Uniform(); }
  bool Bernoulli(double p_true) { return Uniform() < p_true; }

 private:
  std::mt19937_64 engine_;
};

// Stream ids, one per consumer of randomness.
enum class RngStream : std::uint64_t { kChannel = 1, kTraffic = 2, kBootstrap = 3, kTest = 100 };

inline Rng MakeRng(std::uint64_t seed, RngStream stream) { return Rng(seed, static_cast<std::uint64_t>(stream)); }

}  // namespace tandem
