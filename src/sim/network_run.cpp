#include "sim/network_run.h"

#include "sim/cosim_loop.h"
#include "sim/model_plant.h"
#include "sim/net/network_outputs.h"
#include "sim/net/network_setup.h"
#include "sim/net/rpnc_cell.h"
#include "sim/parts/platoon_members.h"
#include "sim/platoon/cruise.h"
#include "sim/process/run_folder.h"
#include "sim/record/recorder.h"
#include "sim/run.h"

namespace tandem::sim {

RunSummary RunNetworkOnly(const Scenario& scenario, const NetworkRunOptions& options) {
  const RunFolder folder(options.out_dir, RunFolderOptions{options.force, {}, ProtectedPaths(scenario), "network"});
  const std::vector<Member> members = PlatoonMembers(scenario);
  const NetworkSetup setup = BuildNetworkSetup(scenario);
  RpncCell cell(scenario, setup, members, options.out_dir);
  ModelPlant plant(scenario, members);
  Cruise cruise(members.size());
  Recorder recorder(scenario, members, options.out_dir, "network", plant.kind(),
                    SpacingPolicy{scenario.control.desired_gap_m, 0.0});
  RunLoop({plant, cruise, cell, recorder}, scenario.steps, scenario.name + " network", options.show_progress);
  WriteTopologyJson(options.out_dir / "topology.json", cell.rpnc().topology());
  return recorder.Finish(cell, "");
}

}  // namespace tandem::sim
