#pragma once

#include "network/rpnc_config.h"
#include "network/rpnc_state.h"
#include "network/topology.h"

// The packets' side of an R-PNC step (docs/method.md 1.5, "Each step"):
// creating them, giving way to fresher ones, best-effort attempts where the
// plan leaves resources idle, and the capacity check.
namespace tandem::network {

// Creates the packets the flows send at k, with their pinned or forced
// delays and their first promise (made when they were future traffic),
// then skips unpromised packets beyond the newest few of each flow.
void CreatePackets(RpncState& state, const RpncConfig& config, int k);

// Where no reliable schedule fits in the horizon (a bad channel), the plan
// leaves packets waiting and resources idle. A packet that the plan does not
// move now, stalest flow first and newest first within a flow, may then try
// one attempt on a link whose groups are all free this step. It makes no
// promise, and so breaks none; a success only makes information fresher.
// Radio links only, and only those that exist now (available_now[link];
// empty: every link).
void StartBestEffortHops(RpncState& state, const Topology& topology, int k,
                         const std::vector<bool>& available_now = {});

// Counts the groups loaded beyond their capacity at k (must stay 0).
void CheckCapacity(RpncState& state, const Topology& topology, int k);

// Records a delivery: the receiver holds the packet from arrival_step on.
void Deliver(RpncState& state, PacketRecord& record, int arrival_step);

// A packet is obsolete once a newer packet of its flow has been delivered:
// it is dropped, and its hop with it.
void DropObsolete(RpncState& state);

}  // namespace tandem::network
