#include "network/channel.h"

#include <cmath>

namespace tandem::network {

double PathLoss::Factor(double distance_m) const {
  if (!enabled) return 1.0;
  return 1.0 / (1.0 + std::exp((distance_m - midpoint_m) / width_m));
}

ChannelRealisation::ChannelRealisation(Dtmc chain, int link_count, std::uint64_t seed)
    : chain_(std::move(chain)), rng_(MakeRng(seed, RngStream::kChannel)) {
  CheckDtmc(chain_);
  // Every link starts in a state drawn from the stationary distribution.
  const Eigen::RowVectorXd stationary = StationaryDistribution(chain_);
  states_.resize(static_cast<std::size_t>(link_count));
  luck_.resize(static_cast<std::size_t>(link_count));
  for (auto& state : states_) {
    double u = rng_.Uniform();
    state = 0;
    while (state + 1 < chain_.states() && u >= stationary(state)) u -= stationary(state++);
  }
  for (auto& luck : luck_) luck = rng_.Uniform();
}

void ChannelRealisation::Advance() {
  for (std::size_t j = 0; j < states_.size(); ++j) {
    double u = rng_.Uniform();
    int next = 0;
    const auto row = chain_.transition.row(states_[j]);
    while (next + 1 < chain_.states() && u >= row(next)) u -= row(next++);
    states_[j] = next;
    luck_[j] = rng_.Uniform();
  }
}

bool ChannelRealisation::AttemptSucceeds(int link, double success_factor) const {
  const auto j = static_cast<std::size_t>(link);
  return luck_[j] < chain_.success_probability(states_[j]) * success_factor;
}

Eigen::RowVectorXd ChannelRealisation::KnownDistribution(int link) const {
  Eigen::RowVectorXd pi = Eigen::RowVectorXd::Zero(chain_.states());
  pi(states_[static_cast<std::size_t>(link)]) = 1.0;
  return pi;
}

}  // namespace tandem::network
