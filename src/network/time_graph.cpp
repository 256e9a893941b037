#include "network/time_graph.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tandem::network {
namespace {

struct Reach {
  bool reached{false};
  int previous_node{-1};  // -1: the source at the start
  int previous_step{-1};
  bool waited{false};
};

}  // namespace

std::optional<EarliestArrival> FindEarliestArrival(int node_count, const std::vector<TimeVaryingEdge>& edges,
                                                   int source, int target, int start_step, int last_step) {
  if (source < 0 || source >= node_count || target < 0 || target >= node_count) {
    throw std::invalid_argument("FindEarliestArrival: expected nodes in [0, " + std::to_string(node_count) +
                                "), got source " + std::to_string(source) + " and target " +
                                std::to_string(target));
  }
  const int span = last_step - start_step + 1;
  if (span <= 0) return std::nullopt;
  // reach[t][n]: node n can hold the packet at step start_step + t.
  std::vector<std::vector<Reach>> reach(static_cast<std::size_t>(span),
                                        std::vector<Reach>(static_cast<std::size_t>(node_count)));
  auto at = [&](int t, int n) -> Reach& { return reach[static_cast<std::size_t>(t)][static_cast<std::size_t>(n)]; };
  at(0, source).reached = true;
  for (int t = 0; t < span; ++t) {
    if (at(t, target).reached) {
      EarliestArrival result;
      result.arrival_step = start_step + t;
      // Walk back, skipping waits, to list the hops.
      int n = target;
      int s = t;
      while (!(n == source && at(s, n).previous_node < 0)) {
        const Reach& r = at(s, n);
        if (!r.waited) {
          result.nodes.push_back(n);
          result.start_steps.push_back(start_step + r.previous_step);
        }
        n = r.previous_node;
        s = r.previous_step;
      }
      result.nodes.push_back(source);
      std::reverse(result.nodes.begin(), result.nodes.end());
      std::reverse(result.start_steps.begin(), result.start_steps.end());
      return result;
    }
    for (int n = 0; n < node_count; ++n) {
      if (!at(t, n).reached) continue;
      if (t + 1 < span && !at(t + 1, n).reached) at(t + 1, n) = {true, n, t, true};
      for (const TimeVaryingEdge& edge : edges) {
        if (edge.from != n) continue;
        const int absolute = start_step + t;
        if (absolute >= static_cast<int>(edge.weights.size())) continue;
        const int w = edge.weights[static_cast<std::size_t>(absolute)];
        if (w < 1 || t + w >= span) continue;
        if (!at(t + w, edge.to).reached) at(t + w, edge.to) = {true, n, t, false};
      }
    }
  }
  return std::nullopt;
}

}  // namespace tandem::network
