#pragma once

#include "network/rpnc_config.h"
#include "network/rpnc_state.h"

namespace tandem::network {

// Publishes tau_k and d_{k..k+H_net-1} of every flow (docs/method.md 1.6)
// into state.predictions, from the promises, the planned future arrivals,
// and the pinned and forced delays.
void PublishPredictions(RpncState& state, const RpncConfig& config, int k);

}  // namespace tandem::network
