// The tandem command line: wiring only. Exit codes: 0 success, 1 a failure
// during a run, 2 bad usage or bad input.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "app/report.h"
#include "core/errors.h"
#include "render/render.h"
#include "scenario/scenario_loader.h"
#include "sim/compare.h"
#include "sim/network_run.h"
#include "sim/run.h"
#include "sim/sumo_plant.h"
#include "sim/sumo_session.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitRuntime = 1;
constexpr int kExitInput = 2;

struct RunFlags {
  std::string scenario_file;
  std::string method{"predicted"};
  std::string out_dir;
  std::optional<std::uint64_t> seed;
  std::optional<int> traci_port;
  std::string traci_host{"localhost"};
  bool no_render{false};
  bool quiet{false};
  std::string plant{"sumo"};
  std::string qp_backend{"clp"};
};

std::filesystem::path OutDir(const RunFlags& flags, const tandem::Scenario& scenario) {
  return flags.out_dir.empty() ? std::filesystem::path("out") / scenario.name : std::filesystem::path(flags.out_dir);
}

tandem::Scenario LoadWithOverrides(const RunFlags& flags) {
  tandem::Scenario scenario = tandem::LoadScenario(flags.scenario_file);
  if (flags.seed) scenario.seed = *flags.seed;
  return scenario;
}

void RenderAndReport(const std::filesystem::path& dir, bool quiet) {
  const tandem::render::RenderResult result = tandem::render::RenderFolder(dir);
  if (quiet) return;
  std::cout << "rendered " << result.plots.size() << " plots to " << (dir / "plots").string() << " and "
            << result.videos.size() << " video to " << (dir / "video").string() << "\n";
}

int Run(const RunFlags& flags) {
  const tandem::Scenario scenario = LoadWithOverrides(flags);
  tandem::sim::RunOptions options;
  options.method = *tandem::control::ParseMethod(flags.method);  // CLI11 checked the name
  options.out_dir = OutDir(flags, scenario);
  options.plant = flags.plant == "model" ? tandem::sim::PlantKind::kModel : tandem::sim::PlantKind::kSumo;
  options.qp_backend = *tandem::control::ParseQpBackend(flags.qp_backend);  // CLI11 checked the name
  options.traci_port = flags.traci_port;
  options.traci_host = flags.traci_host;
  options.show_progress = !flags.quiet;
  tandem::sim::RunSummary summary;
  try {
    summary = tandem::sim::RunScenario(scenario, options);
  } catch (const tandem::RuntimeFailure& failure) {
    throw tandem::RuntimeFailure(std::string(failure.what()) + "\nthe outputs written so far are in " +
                                 options.out_dir.string() + " (summary.json says completed: false)");
  }
  if (!flags.quiet) tandem::app::PrintRunReport(std::cout, summary, options.out_dir);
  if (!flags.no_render) RenderAndReport(options.out_dir, flags.quiet);
  return kExitOk;
}

int RunNetwork(const RunFlags& flags) {
  const tandem::Scenario scenario = LoadWithOverrides(flags);
  tandem::sim::NetworkRunOptions options;
  options.out_dir = OutDir(flags, scenario) / "network";
  if (!flags.out_dir.empty()) options.out_dir = flags.out_dir;
  options.show_progress = !flags.quiet;
  const tandem::sim::RunSummary summary = tandem::sim::RunNetworkOnly(scenario, options);
  if (!flags.quiet) {
    const auto& packets = summary.network->at("packets");
    std::cout << scenario.name << " / network alone: " << summary.steps_done << " steps, " << packets.at("promised")
              << " packets promised, on time " << packets.at("on_time_fraction") << " (phi " << scenario.network.phi
              << "), " << summary.wall_s << " s\n"
              << "outputs: " << options.out_dir.string() << "/{topology.json, packets.csv, hops.csv, steps.csv, summary.json}\n";
  }
  return kExitOk;
}

int Compare(const RunFlags& flags, const std::string& plant, const std::string& backend, bool sweep,
            const std::vector<std::string>& methods) {
  const tandem::Scenario scenario = LoadWithOverrides(flags);
  tandem::sim::CompareOptions options;
  options.plant = plant == "model" ? tandem::sim::PlantKind::kModel : tandem::sim::PlantKind::kSumo;
  options.out_dir = flags.out_dir.empty()
                        ? std::filesystem::path("out") / scenario.name / (plant == "model" ? "compare-model" : "")
                        : std::filesystem::path(flags.out_dir);
  options.qp_backend = *tandem::control::ParseQpBackend(backend);  // CLI11 checked the name
  options.show_progress = !flags.quiet;
  options.traci_port = flags.traci_port;
  if (!methods.empty()) {
    options.methods.clear();
    for (const std::string& name : methods) options.methods.push_back(*tandem::control::ParseMethod(name));
  }
  if (sweep) {
    const auto cells = tandem::sim::RunWeightSweep(scenario, options);
    if (!flags.quiet) tandem::app::PrintSweep(std::cout, scenario, cells, options.out_dir);
    return kExitOk;
  }
  const auto results = tandem::sim::RunComparison(scenario, options);
  if (!flags.quiet) tandem::app::PrintComparison(std::cout, scenario, results, options.out_dir, plant);
  if (!flags.no_render) RenderAndReport(options.out_dir, flags.quiet);
  return kExitOk;
}

int Validate(const std::string& file) {
  const tandem::Scenario scenario = tandem::LoadScenario(file);
  std::cout << file << ": ok (" << scenario.name << ", " << scenario.steps << " steps of "
            << scenario.step_length_s << " s, " << tandem::VehicleIds(scenario).size() << " vehicles)\n";
  return kExitOk;
}

int PrintSumoArguments(const RunFlags& flags, int port) {
  const tandem::Scenario scenario = LoadWithOverrides(flags);
  tandem::sim::SumoPlantOptions plant;
  plant.out_dir = std::filesystem::absolute(OutDir(flags, scenario));
  const tandem::sim::SumoOptions options = tandem::sim::SumoOptionsFor(scenario, plant);
  std::cout << "sumo";
  for (const std::string& arg : tandem::sim::SumoArguments(options)) std::cout << ' ' << arg;
  std::cout << " --remote-port " << port << '\n';
  return kExitOk;
}

void AddRunFlags(CLI::App& command, RunFlags& flags) {
  command.add_option("SCENARIO", flags.scenario_file, "Scenario file (YAML, see docs/scenario.md)")->required();
  command.add_option("--out", flags.out_dir, "Output folder (default: out/<scenario name>)");
  command.add_option("--seed", flags.seed, "Seed, overriding the scenario's");
}


// Every subcommand's flags, filled in by CLI11.
struct Commands {
  RunFlags run, network, compare, sumo;
  std::string compare_plant{"sumo"};
  std::string compare_backend{"clp"};
  bool compare_sweep{false};
  std::vector<std::string> compare_methods;
  std::string render_dir;
  std::string validate_file;
  int sumo_port{8813};
  CLI::App* run_command{};
  CLI::App* network_command{};
  CLI::App* compare_command{};
  CLI::App* render_command{};
  CLI::App* validate_command{};
  CLI::App* sumo_command{};
};

void AddRunCommand(CLI::App& app, Commands& c) {
  CLI::App* run = c.run_command = app.add_subcommand("run", "Run a scenario with one control method (SUMO by default)");
  AddRunFlags(*run, c.run);
  run->add_option("--method", c.run.method, "Control method")
      ->check(CLI::IsMember(tandem::control::MethodNames()))
      ->capture_default_str();
  run->add_option("--plant", c.run.plant, "Plant: sumo, or model (the exact vehicle model)")
      ->check(CLI::IsMember({"sumo", "model"}))
      ->capture_default_str();
  run->add_option("--qp", c.run.qp_backend, "QP backend")
      ->check(CLI::IsMember(tandem::control::QpBackendNames()))
      ->capture_default_str();
  run->add_option("--traci", c.run.traci_port,
                  "Connect with TraCI to a sumo or sumo-gui started with --remote-port PORT "
                  "(its options: tandem sumo-args)")
      ->check(CLI::Range(1, 65535));
  run->add_option("--traci-host", c.run.traci_host, "Host of the TraCI server")->capture_default_str();
  run->add_flag("--no-render", c.run.no_render, "Do not draw plots and video at the end");
  run->add_flag("--quiet", c.run.quiet, "Print nothing but errors; no progress bar");
}

void AddCompareCommand(CLI::App& app, Commands& c) {
  CLI::App* compare = c.compare_command = app.add_subcommand(
      "compare", "Run every method on the same seed (SUMO or the model plant) and print the table");
  AddRunFlags(*compare, c.compare);
  compare->add_option("--plant", c.compare_plant, "Plant: sumo, or model (the exact vehicle model)")
      ->check(CLI::IsMember({"sumo", "model"}))
      ->capture_default_str();
  compare->add_option("--traci", c.compare.traci_port, "Connect with TraCI (as for run)")->check(CLI::Range(1, 65535));
  compare->add_option("--qp", c.compare_backend, "QP backend")
      ->check(CLI::IsMember(tandem::control::QpBackendNames()))
      ->capture_default_str();
  compare->add_option("--methods", c.compare_methods, "Methods to run (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(tandem::control::MethodNames()));
  compare->add_flag("--sweep-weights", c.compare_sweep,
                    "Repeat for input weight 0.01, 0.1, 1 and speed weight 0.1, 1 (docs/method.md 2.7)");
  compare->add_flag("--no-render", c.compare.no_render, "Do not draw plots and video at the end");
  compare->add_flag("--quiet", c.compare.quiet, "Print nothing but errors; no progress bar");
}

void AddOtherCommands(CLI::App& app, Commands& c) {
  c.network_command = app.add_subcommand(
      "network", "Run the communication realm alone (R-PNC), vehicles on straight scripted paths");
  AddRunFlags(*c.network_command, c.network);
  c.network_command->add_flag("--quiet", c.network.quiet, "Print nothing but errors; no progress bar");

  c.render_command = app.add_subcommand("render", "Draw the plots and video of a finished run or compare folder");
  c.render_command->add_option("RUN_DIR", c.render_dir, "A folder that tandem run or tandem compare wrote")->required();

  c.validate_command = app.add_subcommand("validate", "Check a scenario file and exit 0, or 2 with the reason");
  c.validate_command->add_option("FILE", c.validate_file, "Scenario file")->required();

  c.sumo_command = app.add_subcommand(
      "sumo-args", "Print the sumo command line that a TraCI server for this scenario needs");
  AddRunFlags(*c.sumo_command, c.sumo);
  c.sumo_command->add_option("--port", c.sumo_port, "Remote port")->capture_default_str()->check(CLI::Range(1, 65535));
}

int Dispatch(const Commands& c) {
  if (*c.run_command) return Run(c.run);
  if (*c.validate_command) return Validate(c.validate_file);
  if (*c.render_command) {
    RenderAndReport(c.render_dir, false);
    return kExitOk;
  }
  if (*c.network_command) return RunNetwork(c.network);
  if (*c.compare_command) return Compare(c.compare, c.compare_plant, c.compare_backend, c.compare_sweep, c.compare_methods);
  if (*c.sumo_command) return PrintSumoArguments(c.sumo, c.sumo_port);
  return kExitInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tandem: co-simulation of distributed MPC platoons over a scheduled cellular network"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tandem 0.1.0");
  Commands commands;
  AddRunCommand(app, commands);
  AddOtherCommands(app, commands);
  AddCompareCommand(app, commands);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitInput;
  }
  try {
    return Dispatch(commands);
  } catch (const tandem::InputError& error) {
    std::cerr << "tandem: " << error.what() << '\n';
    return kExitInput;
  } catch (const tandem::RuntimeFailure& error) {
    std::cerr << "tandem: " << error.what() << '\n';
    return kExitRuntime;
  } catch (const std::exception& error) {
    std::cerr << "tandem: internal error: " << error.what() << '\n';
    return kExitRuntime;
  }
}
