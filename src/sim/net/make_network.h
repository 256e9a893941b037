#pragma once

#include <filesystem>
#include <memory>
#include <optional>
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
// does not depend on how many). With `stream_dir`, R-PNC's cell writes its
// packets.csv and hops.csv there as the run goes (RpncCell).
std::unique_ptr<Network> MakeNetwork(const control::MethodSpec& method, const Scenario& scenario,
                                     const std::vector<Member>& members, int solve_threads = 1,
                                     const std::optional<std::filesystem::path>& stream_dir = std::nullopt);

}  // namespace tandem::sim
