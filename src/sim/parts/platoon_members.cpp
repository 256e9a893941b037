#include "sim/parts/platoon_members.h"

namespace tandem::sim {

std::vector<Member> PlatoonMembers(const Scenario& scenario) {
  std::vector<Member> members;
  for (const Platoon& platoon : scenario.platoons) {
    const std::size_t leader = members.size();
    for (std::size_t i = 0; i < platoon.vehicles.size(); ++i) {
      Member m;
      m.spec = &platoon.vehicles[i];
      m.platoon = &platoon;
      m.leader = leader;
      if (i > 0) m.predecessor = members.size() - 1;
      m.has_follower = i + 1 < platoon.vehicles.size();
      if (i == 0) m.reference = ReferenceOf(scenario, *m.spec);
      members.push_back(std::move(m));
    }
  }
  const auto& flows = scenario.network.flows;
  for (std::size_t f = 0; f < flows.size(); ++f) {
    for (Member& m : members) {
      if (m.is_leader() || m.spec->id != flows[f].to) continue;
      Member& predecessor = members[*m.predecessor];
      if (predecessor.spec->id != flows[f].from) continue;
      m.flow_in = f;
      predecessor.flow_out = f;
    }
  }
  return members;
}

}  // namespace tandem::sim
