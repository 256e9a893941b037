#pragma once

#include <vector>

#include "scenario/scenario.h"
#include "sim/reference_signal.h"

namespace tandem::sim {

// One platoon member, flattened across platoons in scenario order: the one
// place where the loop, the plants, the controllers and the recorder learn
// who follows whom and which flows connect them.
struct Member {
  const VehicleSpec* spec{};
  const Platoon* platoon{};
  int predecessor{-1};  // index into the member list; -1 for a leader
  int leader{-1};       // the platoon's leader
  bool has_follower{false};
  int flow_in{-1};   // the flow predecessor -> this vehicle, if any
  int flow_out{-1};  // the flow this vehicle -> its follower, if any
  LeaderReference reference;  // leaders only (docs/method.md 2.7)

  bool is_leader() const { return predecessor < 0; }
};

std::vector<Member> PlatoonMembers(const Scenario& scenario);

}  // namespace tandem::sim
