#pragma once

#include <vector>

#include "network/path_arrival.h"
#include "network/rpnc_config.h"
#include "network/rpnc_state.h"
#include "network/topology.h"

namespace tandem::network {

// Publishes tau_k and d_{k..k+H_net-1} of every flow (docs/method.md 1.6)
// into state.predictions, from the promises, the planned future arrivals,
// and the pinned and forced delays. `links` (each link's channel at k) is
// read only where the configuration asks for path deadlines or likely
// delays (docs/method.md 1.6a); it may be empty otherwise.
void PublishPredictions(RpncState& state, const Topology& topology, const RpncConfig& config, int k,
                        const std::vector<LinkForecast>& links);

}  // namespace tandem::network
