#pragma once

#include <memory>
#include <vector>

#include "control/method.h"
#include "scenario/scenario.h"
#include "sim/parts/network.h"
#include "sim/parts/platoon_members.h"

namespace tandem::sim {

// The network a method's row names (control/method.cpp), publishing what
// its commitment reads. Throws InputError where the scenario's network
// cannot carry its flows (BuildNetworkSetup).
std::unique_ptr<Network> MakeNetwork(const control::MethodSpec& method, const Scenario& scenario,
                                     const std::vector<Member>& members);

}  // namespace tandem::sim
