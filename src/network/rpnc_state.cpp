#include "network/rpnc_state.h"

#include <algorithm>
#include <iterator>

#include "network/rpnc_config.h"

namespace tandem::network {

std::string PacketOutcomeName(PacketOutcome outcome) {
  switch (outcome) {
    case PacketOutcome::kPending: return "pending";
    case PacketOutcome::kDelivered: return "delivered";
    case PacketOutcome::kSuperseded: return "superseded";
    case PacketOutcome::kSkipped: return "skipped";
  }
  return "pending";
}

void RpncState::ForgetFinished() {
  active.erase(std::remove_if(active.begin(), active.end(),
                              [&](int id) { return packet(id).outcome != PacketOutcome::kPending; }),
               active.end());
}

int RpncState::held_at(int flow, int step) const {
  const auto& changes = held_since[static_cast<std::size_t>(flow)];
  // The last change at or before `step`; the changes are in order of step.
  const auto after = std::upper_bound(changes.begin(), changes.end(), step,
                                      [](int s, const std::pair<int, int>& change) { return s < change.first; });
  return after == changes.begin() ? kInitialKnowledgeSentStep : std::prev(after)->second;
}

bool IsBaseStation(const Topology& topology, int node) {
  return topology.nodes()[static_cast<std::size_t>(node)].kind == NodeKind::kBaseStation;
}

const ForcedDelayConfig* RpncConfig::ForcedDelayOf(int flow, int sent_step) const {
  // The last entry wins, as a scenario's later line overrides an earlier one.
  const ForcedDelayConfig* found = nullptr;
  for (const ForcedDelayConfig& forced : forced_delays) {
    if (forced.flow == flow && forced.sent_step == sent_step) found = &forced;
  }
  return found;
}

}  // namespace tandem::network
