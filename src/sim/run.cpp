#include "sim/run.h"

#include <algorithm>
#include <fstream>
#include <memory>
#include <new>
#include <stdexcept>

#include "core/errors.h"
#include "scenario/scenario_loader.h"
#include "sim/cosim_loop.h"
#include "sim/model_plant.h"
#include "sim/net/make_network.h"
#include "sim/parts/platoon_members.h"
#include "sim/platoon/cacc_platoon.h"
#include "sim/platoon/dmpc_platoon.h"
#include "sim/process/interrupt.h"
#include "sim/process/run_folder.h"
#include "sim/process/thread_pool.h"
#include "sim/record/provenance.h"
#include "sim/record/recorder.h"
#include "sim/sumo/sumo_plant.h"

namespace tandem::sim {
namespace {

std::unique_ptr<Controllers> MakeControllers(const Scenario& scenario, const std::vector<Member>& members,
                                             const RunOptions& options) {
  switch (control::SpecOf(options.method).controller) {
    case control::Controller::kDmpc: {
      auto platoon = options.qp_solver_factory
                         ? std::make_unique<DmpcPlatoon>(scenario, members, options.method, options.qp_solver_factory())
                         : std::make_unique<DmpcPlatoon>(scenario, members, options.method, options.qp_backend);
      platoon->SetThreads(options.threads == 0 ? DefaultThreads() : options.threads);
      return platoon;
    }
    case control::Controller::kPathCacc:
    case control::Controller::kPloeg: return std::make_unique<CaccPlatoon>(scenario, members, options.method);
  }
  throw std::logic_error("MakeControllers: a controller without a case");
}

std::unique_ptr<Plant> MakePlant(const Scenario& scenario, const std::vector<Member>& members,
                                 const RunOptions& options) {
  if (options.plant == PlantKind::kModel) return std::make_unique<ModelPlant>(scenario, members);
  SumoPlantOptions sumo;
  sumo.out_dir = options.out_dir;
  sumo.traci_port = options.traci_port;
  sumo.traci_host = options.traci_host;
  sumo.traci_timeout_s = options.traci_timeout_s;
  sumo.traci_connect_timeout_s = options.traci_connect_timeout_s;
  sumo.quiet = !options.show_progress;
  sumo.gui = options.gui;
  sumo.screenshot = options.gui_screenshot;
  return std::make_unique<SumoPlant>(scenario, members, sumo);
}

}  // namespace

std::vector<std::filesystem::path> ProtectedPaths(const Scenario& scenario) {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  return {scenario.source_file, scenario.sumo.network_file, error ? std::filesystem::path() : executable};
}

SpacingPolicy SpacingOf(const Scenario& scenario, control::Method method) {
  switch (control::SpecOf(method).controller) {
    case control::Controller::kPloeg: return {scenario.ploeg.standstill_m, scenario.ploeg.headway_s};
    case control::Controller::kDmpc: return {scenario.control.desired_gap_m, scenario.control.time_headway_s};
    case control::Controller::kPathCacc: return {scenario.control.desired_gap_m, 0.0};
  }
  throw std::logic_error("SpacingOf: a controller without a case");
}

std::string PlantKindName(PlantKind plant) { return plant == PlantKind::kModel ? "model" : "sumo"; }

RunSummary RunScenario(const Scenario& scenario, const RunOptions& options) {
  // A TraCI server writes its own fcd.xml and sumo.log into the folder.
  RunFolderOptions folder_options;
  folder_options.force = options.force;
  if (options.traci_port) folder_options.keep = {"fcd.xml", "sumo.log"};
  folder_options.protected_paths = ProtectedPaths(scenario);
  folder_options.command = "run";
  const RunFolder folder(options.out_dir, folder_options);
  const std::vector<Member> members = PlatoonMembers(scenario);
  const std::unique_ptr<Controllers> controllers = MakeControllers(scenario, members, options);
  const std::unique_ptr<Network> network =
      MakeNetwork(control::SpecOf(options.method), scenario, members,
                  options.threads == 0 ? DefaultThreads() : options.threads, options.out_dir);
  Recorder recorder(scenario, members, options.out_dir, control::MethodName(options.method),
                    PlantKindName(options.plant), SpacingOf(scenario, options.method));
  try {
    // The plant closes, and SUMO flushes fcd.xml, before the summary is written.
    const std::unique_ptr<Plant> plant = MakePlant(scenario, members, options);
    recorder.SetPlantInfo(plant->backend(), plant->version());
    WriteProvenance(
        options.out_dir, scenario,
        {control::MethodName(options.method), PlantKindName(options.plant), control::QpBackendName(options.qp_backend),
         plant->backend(), plant->version(), options.command_line});
    RunLoop({*plant, *controllers, *network, recorder}, scenario.steps,
            scenario.name + " " + control::MethodName(options.method), options.show_progress);
  } catch (const RuntimeFailure& failure) {
    recorder.Finish(*network, failure.what());
    throw;
  } catch (const std::bad_alloc&) {
    // The summary says so, with what the rows hold (docs/reliability.md).
    const std::string failure = "out of memory (std::bad_alloc); the scenario needs more than this machine has";
    recorder.Finish(*network, failure);
    throw RuntimeFailure(failure);
  }
  return recorder.Finish(*network, "");
}

bool WriteSummaryAfterCrash(const Scenario& scenario, const RunOptions& options, int signal) {
  const std::filesystem::path summary_file = options.out_dir / "summary.json";
  if (!std::filesystem::exists(options.out_dir / "steps.csv") || std::filesystem::exists(summary_file)) {
    RecordAfterCrash(options.out_dir);  // what it wrote is Tandem's all the same
    return false;
  }
  std::ifstream steps(options.out_dir / "steps.csv");
  long lines = 0;
  for (std::string line; std::getline(steps, line);) ++lines;
  const long vehicles = static_cast<long>(VehicleIds(scenario).size());
  RunSummary summary;
  summary.scenario = scenario.name;
  summary.scenario_file = scenario.source_file;
  summary.method = control::MethodName(options.method);
  summary.plant = PlantKindName(options.plant);
  summary.seed = scenario.seed;
  summary.steps_planned = scenario.steps;
  summary.steps_done = static_cast<int>(std::max(0L, lines - 1) / std::max(1L, vehicles));
  summary.step_length_s = scenario.step_length_s;
  summary.base_stations = scenario.network.base_stations;
  const std::string when =
      summary.steps_done == 0 ? "before the first step" : "after step " + std::to_string(summary.steps_done - 1);
  summary.failure = "the simulation process died by " + SignalName(signal) + " " + when +
                    " (an abort inside SUMO, most likely; see sumo.log); costs were not computed";
  WriteSummaryJson(summary_file, summary);
  RecordAfterCrash(options.out_dir);
  return true;
}

}  // namespace tandem::sim
