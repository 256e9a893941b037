#include "network/path_arrival.h"

#include <stdexcept>

namespace tandem::network {
namespace {

// success[t]: the probability that a hop whose first attempt is at relative
// step `start` first succeeds at step t, for t < horizon.
std::vector<double> FirstSuccess(const LinkForecast& link, int start, int horizon, const std::vector<bool>* usable) {
  std::vector<double> success(static_cast<std::size_t>(horizon), 0.0);
  if (start >= horizon) return success;
  if (link.latency_steps > 0) {  // a wired hop: certain, after its latency
    const int end = start + link.latency_steps - 1;
    if (end < horizon) success[static_cast<std::size_t>(end)] = 1.0;
    return success;
  }
  const Eigen::RowVectorXd fail =
      (Eigen::VectorXd::Ones(link.chain.states()) - link.chain.success_probability).transpose();
  // P(state at t, every attempt so far failed), entering step t.
  Eigen::RowVectorXd alive = PredictDistribution(link.chain, link.distribution, start);
  for (int t = start; t < horizon; ++t) {
    const bool exists = link.available.empty() || link.available[static_cast<std::size_t>(t)];
    if (!exists || (usable && !(*usable)[static_cast<std::size_t>(t)])) {
      alive = alive * link.chain.transition;  // no attempt: the channel moves on
      continue;
    }
    const Eigen::RowVectorXd failed = alive.cwiseProduct(fail);
    success[static_cast<std::size_t>(t)] = alive.sum() - failed.sum();
    alive = failed * link.chain.transition;
  }
  return success;
}

}  // namespace

std::vector<double> PathArrivalCdf(const std::vector<LinkForecast>& hops, int first_start, int horizon,
                                   const std::vector<std::vector<bool>>& usable) {
  if (hops.empty()) throw std::invalid_argument("path arrival: expected at least one hop");
  if (first_start < 0) throw std::invalid_argument("path arrival: expected a start step >= 0");
  if (!usable.empty() && usable.size() != hops.size())
    throw std::invalid_argument("path arrival: expected a usable mask per hop");
  for (const auto& mask : usable) {
    if (mask.size() < static_cast<std::size_t>(horizon))
      throw std::invalid_argument("path arrival: expected a usable mask over the horizon");
  }
  auto mask_of = [&](std::size_t h) { return usable.empty() ? nullptr : &usable[h]; };
  // done[t]: the probability that the hops so far end with a success at t.
  std::vector<double> done = FirstSuccess(hops.front(), first_start, horizon, mask_of(0));
  for (std::size_t h = 1; h < hops.size(); ++h) {
    std::vector<double> next(static_cast<std::size_t>(horizon), 0.0);
    for (int t = 0; t + 1 < horizon; ++t) {
      const double reached = done[static_cast<std::size_t>(t)];
      if (reached == 0.0) continue;
      const std::vector<double> hop = FirstSuccess(hops[h], t + 1, horizon, mask_of(h));
      for (int u = t + 1; u < horizon; ++u)
        next[static_cast<std::size_t>(u)] += reached * hop[static_cast<std::size_t>(u)];
    }
    done = std::move(next);
  }
  std::vector<double> cdf(static_cast<std::size_t>(horizon) + 1, 0.0);
  for (int t = 0; t < horizon; ++t) {
    cdf[static_cast<std::size_t>(t) + 1] = cdf[static_cast<std::size_t>(t)] + done[static_cast<std::size_t>(t)];
  }
  return cdf;
}

std::optional<int> ArrivalQuantile(const std::vector<double>& cdf, double probability) {
  for (std::size_t t = 0; t < cdf.size(); ++t) {
    // The sums of products carry rounding; phi itself is a decimal.
    if (cdf[t] >= probability - 1e-12) return static_cast<int>(t);
  }
  return std::nullopt;
}

}  // namespace tandem::network
