#include "sim/network_run.h"

#include "network/rpnc.h"
#include "sim/cruise.h"
#include "sim/cosim_loop.h"
#include "sim/model_plant.h"
#include "sim/network_outputs.h"
#include "sim/network_setup.h"
#include "sim/platoon_members.h"
#include "sim/recorder.h"
#include "sim/run_folder.h"

namespace tandem::sim {

RunSummary RunNetworkOnly(const Scenario& scenario, const NetworkRunOptions& options) {
  const RunFolder folder(options.out_dir, options.force);
  const std::vector<Member> members = PlatoonMembers(scenario);
  const NetworkSetup setup = BuildNetworkSetup(scenario);
  network::RpncNetwork network(setup.topology, setup.config, scenario.seed);
  ModelPlant plant(scenario, members);
  Cruise cruise(members.size());
  Recorder recorder(scenario, members, options.out_dir, "network", plant.kind(),
                    SpacingPolicy{scenario.control.desired_gap_m, 0.0});
  RunLoop({plant, cruise, &network, recorder, setup.base_station_positions}, scenario.steps,
          scenario.name + " network", options.show_progress);
  WriteTopologyJson(options.out_dir / "topology.json", network.topology());
  return recorder.Finish(&network, "");
}

}  // namespace tandem::sim
