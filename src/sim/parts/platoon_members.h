#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "scenario/scenario.h"
#include "sim/parts/reference_signal.h"

namespace tandem::sim {

// One platoon member, flattened across platoons in scenario order: the one
// place where the loop, the plants, the controllers and the recorder learn
// who follows whom and which flows connect them.
struct Member {
  const VehicleSpec* spec{};
  const Platoon* platoon{};
  std::optional<std::size_t> predecessor;  // index into the member list; none for a leader
  std::size_t leader{};                    // the platoon's leader (itself, for a leader)
  bool has_follower{false};
  std::optional<std::size_t> flow_in;   // the flow predecessor -> this vehicle, if any
  std::optional<std::size_t> flow_out;  // the flow this vehicle -> its follower, if any
  LeaderReference reference;            // leaders only (docs/method.md 2.7)

  bool is_leader() const { return predecessor < 0; }
};

std::vector<Member> PlatoonMembers(const Scenario& scenario);

}  // namespace tandem::sim
