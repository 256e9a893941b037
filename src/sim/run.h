#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/method.h"
#include "control/qp/qp_solver.h"
#include "scenario/scenario.h"
#include "sim/record/recorder.h"
#include "sim/record/run_summary.h"

namespace tandem::sim {

enum class PlantKind { kSumo, kModel };
std::string PlantKindName(PlantKind plant);

struct RunOptions {
  control::Method method{control::Method::kPredicted};  // as the command line
  PlantKind plant{PlantKind::kSumo};
  std::filesystem::path out_dir;
  std::optional<int> traci_port;  // SUMO only
  std::string traci_host{"localhost"};
  double traci_timeout_s{60.0};          // the longest wait for a TraCI reply (SumoOptions)
  double traci_connect_timeout_s{10.0};  // the longest Tandem tries to connect
  bool show_progress{true};              // false (--quiet) also keeps SUMO's warnings off the console
  control::QpBackend qp_backend{control::QpBackend::kDense};
  bool force{false};  // replace whatever out_dir holds (docs/reliability.md)
  // Start sumo-gui (with --start) and connect to it over TraCI, instead of
  // embedding libsumo; traci_port picks its port (default: a free one).
  bool gui{false};
  std::optional<std::filesystem::path> gui_screenshot;  // with gui: sumo-gui's view half-way, as a PNG
  std::vector<std::string> command_line;                // for provenance.json
  // Threads the vehicles of a step decide on (DmpcPlatoon::SetThreads): 0
  // means the machine's cores. The outputs are the same for any number.
  int threads{1};
  // Replaces qp_backend's solver for the DMPC methods (tools: the QP catalogue recorder).
  std::function<std::unique_ptr<control::QpSolver>()> qp_solver_factory;
};

// What a run into a folder never touches, even with --force: the folders
// that hold the scenario, its network and the executable (RunFolderOptions).
std::vector<std::filesystem::path> ProtectedPaths(const Scenario& scenario);

// The gap a method's followers track (Ploeg's: time headway).
SpacingPolicy SpacingOf(const Scenario& scenario, control::Method method);

// Runs one method on a scenario, on SUMO or on the exact vehicle model, and
// writes steps.csv, timing.csv and summary.json into options.out_dir; on
// SUMO also fcd.xml and sumo.log, and for the DMPC methods packets.csv and
// hops.csv (docs/outputs.md). A failure during the run (a dropped TraCI
// connection, a SUMO error) still writes summary.json with completed =
// false, keeps every row already written, then throws RuntimeFailure.
RunSummary RunScenario(const Scenario& scenario, const RunOptions& options);

// After the process that ran into options.out_dir died by `signal` before
// it could finish (an abort inside SUMO): writes summary.json with
// completed = false, the signal, and the steps whose rows steps.csv holds.
// Does nothing where the run wrote its own summary. Returns whether it wrote.
bool WriteSummaryAfterCrash(const Scenario& scenario, const RunOptions& options, int signal);

}  // namespace tandem::sim
