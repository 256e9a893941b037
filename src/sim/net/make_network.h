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
// R-PNC solves its flows' blocks on `solve_threads` threads (the schedule
// does not depend on how many).
std::unique_ptr<Network> MakeNetwork(const control::MethodSpec& method, const Scenario& scenario,
                                     const std::vector<Member>& members, int solve_threads = 1);

}  // namespace tandem::sim
