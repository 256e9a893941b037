#include "sim/run.h"

#include <memory>

#include "core/errors.h"
#include "network/rpnc.h"
#include "sim/cacc_platoon.h"
#include "sim/cosim_loop.h"
#include "sim/dmpc_platoon.h"
#include "sim/model_plant.h"
#include "sim/network_setup.h"
#include "sim/platoon_members.h"
#include "sim/recorder.h"
#include "sim/sumo_plant.h"

namespace tandem::sim {
namespace {

std::unique_ptr<Controllers> MakeControllers(const Scenario& scenario, const std::vector<Member>& members,
                                             const RunOptions& options) {
  if (control::IsDmpc(options.method)) {
    return std::make_unique<DmpcPlatoon>(scenario, members, options.method, options.qp_backend);
  }
  return std::make_unique<CaccPlatoon>(scenario, members);
}

std::unique_ptr<Plant> MakePlant(const Scenario& scenario, const std::vector<Member>& members,
                                 const RunOptions& options) {
  if (options.plant == PlantKind::kModel) return std::make_unique<ModelPlant>(scenario, members);
  SumoPlantOptions sumo;
  sumo.out_dir = options.out_dir;
  sumo.traci_port = options.traci_port;
  sumo.traci_host = options.traci_host;
  sumo.quiet = !options.show_progress;
  return std::make_unique<SumoPlant>(scenario, members, sumo);
}

}  // namespace

std::string PlantKindName(PlantKind plant) { return plant == PlantKind::kModel ? "model" : "sumo"; }

RunSummary RunScenario(const Scenario& scenario, const RunOptions& options) {
  std::filesystem::create_directories(options.out_dir);
  const std::vector<Member> members = PlatoonMembers(scenario);
  const std::unique_ptr<Controllers> controllers = MakeControllers(scenario, members, options);
  // The DMPC methods' messages cross the scenario's R-PNC network.
  std::optional<NetworkSetup> setup;
  std::optional<network::RpncNetwork> network;
  if (control::IsDmpc(options.method)) {
    setup = BuildNetworkSetup(scenario);
    network.emplace(setup->topology, setup->config, scenario.seed);
  }
  Recorder recorder(scenario, members, options.out_dir, control::MethodName(options.method),
                    PlantKindName(options.plant));
  try {
    // The plant closes, and SUMO flushes fcd.xml, before the summary is written.
    const std::unique_ptr<Plant> plant = MakePlant(scenario, members, options);
    recorder.SetPlantInfo(plant->backend(), plant->version());
    RunLoop({*plant, *controllers, network ? &*network : nullptr, recorder,
             setup ? setup->base_station_positions : std::vector<network::NodePosition>{}},
            scenario.steps, scenario.name + " " + control::MethodName(options.method), options.show_progress);
  } catch (const RuntimeFailure& failure) {
    recorder.Finish(network ? &*network : nullptr, failure.what());
    throw;
  }
  return recorder.Finish(network ? &*network : nullptr, "");
}

}  // namespace tandem::sim
