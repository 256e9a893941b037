#pragma once

#include <filesystem>
#include <vector>

#include "scenario/scenario.h"
#include "sim/parts/platoon_members.h"
#include "sim/sumo/sumo_session.h"

namespace tandem::sim {

// Writes DIR/run.sumocfg and DIR/vehicles.rou.xml: the SUMO side of the run
// (network, additional and route files, Tandem's options and the
// scenario's extra_args, and the platoons' vehicles, types and routes as
// Tandem inserts them), so that `sumo-gui -c DIR/run.sumocfg` opens the
// run's world. SUMO's own models drive the platoons there: Tandem's
// commands are not in it (fcd.xml has the trajectories). The outputs are
// left out, so that running it does not overwrite the run's files.
void WriteSumoConfig(const std::filesystem::path& dir, const Scenario& scenario, const std::vector<Member>& members,
                     const SumoOptions& options);

}  // namespace tandem::sim
