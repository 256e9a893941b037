#pragma once

#include <optional>
#include <vector>

namespace tandem::network {

// A directed edge of the time-varying graph of docs/method.md 1.4: a hop over it
// that starts at step t arrives at t + weights[t]. A weight < 1, or a step
// beyond the list, means the edge cannot be started then.
struct TimeVaryingEdge {
  int from{};
  int to{};
  std::vector<int> weights;
};

struct EarliestArrival {
  int arrival_step{};
  std::vector<int> nodes;        // the path, source first
  std::vector<int> start_steps;  // the step at which each hop starts
};

// The uncontended earliest arrival from `source` at `start_step` to `target`,
// waiting allowed, found on the time-expanded graph up to `last_step`.
// Nothing if the target cannot be reached by then.
std::optional<EarliestArrival> FindEarliestArrival(int node_count, const std::vector<TimeVaryingEdge>& edges,
                                                   int source, int target, int start_step, int last_step);

}  // namespace tandem::network
