#pragma once

#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "network/dtmc.h"

// When a packet arrives if every hop of its path is attempted each step from
// its start until it succeeds, and the next hop starts the step after: the
// retransmissions of the whole path share one deadline (docs/method.md 1.6a,
// Tandem's extension). The paper's per-hop split (docs/method.md 1.3)
// reserves sqrt(phi) on each hop instead.
namespace tandem::network {

// A link's channel as R-PNC knows it at step k: its chain (path loss
// applied) and its state distribution pi_k.
struct LinkForecast {
  Dtmc chain;
  Eigen::RowVectorXd distribution;
  // available[t]: whether the link exists at relative step t (a vehicle's
  // serving cell, docs/method.md 1.7); empty: at every step.
  std::vector<bool> available;
  int latency_steps{0};  // a wired link: it delivers this many steps after its hop starts
};

// cdf[T], T = 0..horizon: the probability that the receiver holds the packet
// from relative step T on (a success at step t is held from t + 1), when the
// first hop starts at relative step `first_start` and `hops` are the path's
// links in order. Attempts end with the horizon. `usable[h][t]`, where given,
// says whether hop h may attempt at relative step t (its own reservation, or
// room its link's groups have left); a step it may not use is waited out.
std::vector<double> PathArrivalCdf(const std::vector<LinkForecast>& hops, int first_start, int horizon,
                                   const std::vector<std::vector<bool>>& usable = {});

// The smallest T with cdf[T] >= probability, or nothing within the horizon.
std::optional<int> ArrivalQuantile(const std::vector<double>& cdf, double probability);

}  // namespace tandem::network
