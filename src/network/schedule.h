#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "network/milp.h"
#include "network/rpnc_config.h"
#include "network/rpnc_state.h"
#include "network/topology.h"

// One R-PNC solve (docs/method.md 1.5), as free functions of the topology,
// the configuration and the state: collect the packets it plans, build the
// receding-horizon MILP, and apply its solution as promises and hops.
namespace tandem::network {

// r_{k+t}^j for every link j and relative step t (docs/method.md 1.3): 0
// where no number of repetitions that ends within the horizon reaches phi.
using RepetitionTable = std::vector<std::vector<int>>;

// A packet as one solve sees it: a real packet, or one that a periodic flow
// will send within the horizon (docs/method.md 1.5, known future traffic).
struct PlanPacket {
  std::optional<int> record;  // packet id; none for a future packet
  int flow{};
  int sent_step{};
  int node{};                        // where it is (or will be) available
  int available{};                   // relative step from which it is there
  std::optional<int> fixed_arrival;  // relative: an in-flight hop into the destination
  std::optional<int> promise;        // relative step it must arrive by (consistency)
};

// y[p, j, t]: packet p starts its hop over link j at relative step t.
struct HopVariable {
  int plan_packet{};
  int link{};
  int start{};
  int reps{};
  int column{};
  bool into_destination{false};
  int end() const { return start + reps; }
};

struct ScheduleMilp {
  MilpProblem problem;
  std::vector<HopVariable> hops;
  std::vector<std::pair<int, int>> slacks;  // (plan packet, slack column)
};

std::vector<PlanPacket> CollectPlan(const Topology& topology, const RpncConfig& config, const RpncState& state, int k);

// Group occupancy [group][t] of the hops already under way: their
// reservations stay fixed (processability).
std::vector<std::vector<int>> Occupancy(const Topology& topology, const RpncConfig& config, const RpncState& state,
                                        int k);

ScheduleMilp BuildScheduleMilp(const Topology& topology, const RpncConfig& config, const RpncState& state, int k,
                               const RepetitionTable& reps, const std::vector<PlanPacket>& plan,
                               const std::vector<std::vector<int>>& occupied);

// Moves promises to the solution's arrivals, remembers the planned future
// arrivals and committed hops, and starts the hops that begin now. Without a
// solution no new hop starts, and every reservation and promise stands.
void ApplySchedule(RpncState& state, const RpncConfig& config, int k, const std::vector<PlanPacket>& plan,
                   const ScheduleMilp& milp, const MilpResult& result);

}  // namespace tandem::network
