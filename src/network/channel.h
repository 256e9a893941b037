#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Dense>

#include "core/rng.h"
#include "network/dtmc.h"

namespace tandem::network {

// The logistic path-loss factor 1 / (1 + exp((d - midpoint) / width)) that
// multiplies every state's success probability (docs/method.md 1.2).
struct PathLoss {
  bool enabled{false};
  double midpoint_m{1000.0};
  double width_m{100.0};
  double Factor(double distance_m) const;
};

// The true channel of every link: one DTMC state per link, advanced once per
// step, and one uniform draw per link per step that decides an attempt made
// then. Both come from the channel's own RNG and are drawn whether or not a
// link is used, so every control method meets the same luck (common random
// numbers, docs/method.md 1.2). No controller sees the draws.
class ChannelRealisation {
 public:
  ChannelRealisation(Dtmc chain, int link_count, std::uint64_t seed);

  // Moves every link's chain to step k + 1 and draws its attempt luck.
  void Advance();
  int state(int link) const { return states_[static_cast<std::size_t>(link)]; }
  // Whether an attempt on `link` at the current step succeeds, given the
  // success factor of its sender-receiver distance.
  bool AttemptSucceeds(int link, double success_factor) const;
  const Dtmc& chain() const { return chain_; }
  // What the network controller knows: the current state, as a distribution.
  Eigen::RowVectorXd KnownDistribution(int link) const;

 private:
  Dtmc chain_;
  Rng rng_;
  std::vector<int> states_;
  std::vector<double> luck_;
};

}  // namespace tandem::network
