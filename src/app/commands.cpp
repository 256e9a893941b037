#include "app/commands.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/report.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/number_format.h"
#include "render/html_report.h"
#include "render/render.h"
#include "scenario/scenario_loader.h"
#include "scenario/starter_scenario.h"
#include "sim/compare.h"
#include "sim/network_run.h"
#include "sim/process/child_process.h"
#include "sim/process/interrupt.h"
#include "sim/process/progress.h"
#include "sim/process/run_folder.h"
#include "sim/run.h"
#include "sim/sumo/sumo_plant.h"
#include "sim/sumo/sumo_session.h"

namespace tandem::app {
namespace {

// --out, or the command's own default under out/<scenario name>/: every
// command a folder of its own (docs/outputs.md), so that none replaces
// another's outputs: `run` <method>/, `compare` compare/ (compare-model/
// on the model plant, sweep/ for --sweep-weights), `network` network/.
std::filesystem::path OutDir(const RunFlags& flags, const Scenario& scenario, const std::string& folder) {
  return flags.out_dir.empty() ? std::filesystem::path("out") / scenario.name / folder
                               : std::filesystem::path(flags.out_dir);
}

ScenarioLoadOptions LoadOptions(bool no_network_check, const std::vector<std::string>& sets) {
  ScenarioLoadOptions load;
  load.check_sumo_network = !no_network_check;
  for (const std::string& set : sets) load.overrides.push_back(ParseSetFlag(set));
  return load;
}

Scenario LoadWithOverrides(const RunFlags& flags) {
  const ScenarioLoadOptions load = LoadOptions(flags.no_network_check, flags.set);
  Scenario scenario = LoadScenario(flags.scenario_file, load);
  if (flags.seed) scenario.seed = *flags.seed;
  // A shorter run of the same scenario: what lies beyond is never reached.
  if (flags.max_steps) scenario.steps = std::min(scenario.steps, *flags.max_steps);
  return scenario;
}

// Each page into the manifest of the folder it lies in: a compare's method
// pages belong to the method folders.
void RecordPages(const std::vector<std::filesystem::path>& pages) {
  for (const auto& page : pages) sim::RecordWrittenFiles(page.parent_path(), {page});
}

void RenderAndReport(const std::filesystem::path& dir, bool quiet, const std::string& figure_formats) {
  const render::FigureFormats formats = *render::ParseFigureFormats(figure_formats);  // CLI11 checked
  sim::RestoreDefaultInterruptHandlers();  // rendering has no step to finish: Ctrl-C ends it
  // One line per figure, and a bar over a video's frames: a long run's video takes a minute.
  std::string current;
  std::unique_ptr<sim::ProgressBar> bar;
  auto progress = [&](const std::string& what, std::size_t done, std::size_t total) {
    if (what != current) {
      bar.reset();
      current = what;
      std::cerr << "render: " << what << (total > 1 ? " (" + std::to_string(total) + " frames)" : "") << '\n';
      if (total > 1) bar = std::make_unique<sim::ProgressBar>("render", static_cast<long>(total), true);
    }
    if (bar) bar->Update(static_cast<long>(done));
  };
  const render::RenderResult result =
      render::RenderFolder(dir, quiet ? render::RenderProgress() : render::RenderProgress(progress), formats);
  bar.reset();
  // The figures are the folder's outputs too: the next command removes them with the rest.
  std::vector<std::filesystem::path> written = result.plots;
  written.insert(written.end(), result.videos.begin(), result.videos.end());
  written.insert(written.end(), result.tables.begin(), result.tables.end());
  sim::RecordWrittenFiles(dir, written);
  RecordPages(render::WriteHtmlReport(dir));
  for (const std::string& warning : result.warnings) std::cerr << "tandem: warning: " << warning << '\n';
  if (quiet) return;
  std::cout << "rendered " << result.figures << " figures (" << render::FigureFormatsText(formats) << ") to "
            << (dir / "plots").string() << " and " << result.videos.size() << " video to " << (dir / "video").string()
            << "; the page: " << (dir / "index.html").string() << "\n";
}

sim::PlantKind PlantOf(const std::string& name) {
  return name == "model" ? sim::PlantKind::kModel : sim::PlantKind::kSumo;
}

sim::RunOptions RunOptionsOf(const RunFlags& flags, const Scenario& scenario) {
  sim::RunOptions options;
  options.method = *control::ParseMethod(flags.method);  // CLI11 checked the name
  options.out_dir = OutDir(flags, scenario, flags.method);
  options.plant = PlantOf(flags.plant);
  options.qp_backend = *control::ParseQpBackend(flags.qp_backend);  // CLI11 checked the name
  options.traci_port = flags.traci_port;
  options.traci_host = flags.traci_host;
  options.traci_timeout_s = flags.traci_timeout_s;
  options.traci_connect_timeout_s = flags.traci_connect_timeout_s;
  options.show_progress = !flags.quiet;
  options.force = flags.force;
  options.gui = flags.gui;
  options.threads = flags.threads;
  if (!flags.gui_screenshot.empty()) options.gui_screenshot = std::filesystem::absolute(flags.gui_screenshot);
  options.command_line = flags.command_line;
  return options;
}

// Runs the simulating part of a command in a child process (docs/reliability.md):
// when SUMO aborts, `after_crash` still writes the summaries, and the
// command ends with exit 1 and one line that says what happened.
int Isolated(const std::function<int()>& body, const std::function<void(int)>& after_crash) {
  // From here on SIGINT and SIGTERM ask the run to stop after its step.
  sim::InstallInterruptHandlers();
  const sim::ChildOutcome outcome = sim::RunInChild([&] { return ExitCodeOf(body); });
  if (!outcome.killed) return outcome.exit_code;
  after_crash(outcome.signal);
  std::cerr << "tandem: the simulation process died by " << sim::SignalName(outcome.signal)
            << "; the outputs written so far are kept, and summary.json says completed: false\n";
  return kExitRuntime;
}

}  // namespace

int RunCommand(const RunFlags& flags) {
  if (flags.gui && flags.plant == "model") throw InputError("--gui shows SUMO, and --plant model has no SUMO");
  const Scenario scenario = LoadWithOverrides(flags);
  const sim::RunOptions options = RunOptionsOf(flags, scenario);
  return Isolated(
      [&] {
        sim::RunSummary summary;
        try {
          summary = sim::RunScenario(scenario, options);
        } catch (const sim::Interrupted&) {
          throw;
        } catch (const SumoUnavailable&) {
          throw;
        } catch (const RuntimeFailure& failure) {
          const bool has_summary = std::filesystem::exists(options.out_dir / "summary.json");
          throw RuntimeFailure(
              std::string(failure.what()) + "\nthe outputs written so far are in " + options.out_dir.string() +
              (has_summary ? " (summary.json says completed: false)" : " (no summary.json: it could not be written)"));
        }
        if (!flags.quiet) PrintRunReport(std::cout, summary, options.out_dir);
        PrintHealthWarnings(std::cerr, summary, "");
        if (!flags.no_render) RenderAndReport(options.out_dir, flags.quiet, flags.figure_formats);
        return flags.strict && !summary.health.clean() ? kExitUnhealthy : kExitOk;
      },
      [&](int signal) { sim::WriteSummaryAfterCrash(scenario, options, signal); });
}

namespace {

// The on-time share that n promised packets, each on time with probability
// phi, stay above but for a 3-sigma fluctuation (binomial).
double PhiLessThreeSigma(double phi, int promised) {
  return promised > 0 ? phi - 3.0 * std::sqrt(phi * (1.0 - phi) / promised) : phi;
}

}  // namespace

int NetworkCommand(const RunFlags& flags) {
  const Scenario scenario = LoadWithOverrides(flags);
  sim::NetworkRunOptions options;
  options.out_dir = OutDir(flags, scenario, "network");
  options.show_progress = !flags.quiet;
  options.force = flags.force;
  return Isolated(
      [&] {
        const sim::RunSummary summary = sim::RunNetworkOnly(scenario, options);
        if (flags.quiet) return kExitOk;
        const auto& packets = summary.network->at("packets");
        auto shown = [&](const char* key, int digits) {
          return packets.contains(key) && packets.at(key).is_number()
                     ? FormatFixed(packets.at(key).get<double>(), digits)
                     : std::string("-");
        };
        std::cout << scenario.name << " / network alone: " << summary.steps_done << " steps, " << packets.at("promised")
                  << " packets promised, published delay " << shown("published_delay_mean_steps", 3)
                  << " steps on average, on time " << shown("on_time_fraction", 4) << " (phi " << scenario.network.phi
                  << ", phi - 3 sigma "
                  << FormatFixed(PhiLessThreeSigma(scenario.network.phi, packets.at("promised")), 4) << "), "
                  << FormatFixed(summary.wall_s, 3) << " s\n";
        if (packets.contains("reliability_split")) {
          std::cout << "path deadlines (network.reliability_split: path); by the schedule's own promises: delay "
                    << shown("schedule_delay_mean_steps", 3) << " steps, on time "
                    << shown("on_time_by_schedule_fraction", 4) << "\n";
        }
        std::cout << "outputs: " << options.out_dir.string()
                  << "/{topology.json, packets.csv, hops.csv, steps.csv, summary.json}\n";
        return kExitOk;
      },
      [](int) {});
}

int CompareCommand(const CompareFlags& flags) {
  const Scenario scenario = LoadWithOverrides(flags.run);
  sim::CompareOptions options;
  options.plant = PlantOf(flags.run.plant);
  options.out_dir = OutDir(flags.run, scenario,
                           flags.sweep                  ? "sweep"
                           : flags.run.plant == "model" ? "compare-model"
                                                        : "compare");
  options.qp_backend = *control::ParseQpBackend(flags.run.qp_backend);  // CLI11 checked the name
  options.show_progress = !flags.run.quiet;
  options.traci_port = flags.run.traci_port;
  options.force = flags.run.force;
  options.command_line = flags.run.command_line;
  options.threads = flags.run.threads;
  if (!flags.methods.empty()) {
    options.methods.clear();
    for (const std::string& name : flags.methods) options.methods.push_back(*control::ParseMethod(name));
  }
  auto after_crash = [&](int signal) {
    for (control::Method method : options.methods) {
      sim::RunOptions run = RunOptionsOf(flags.run, scenario);
      run.method = method;
      run.plant = options.plant;
      run.out_dir = options.out_dir / control::MethodName(method);
      sim::WriteSummaryAfterCrash(scenario, run, signal);
    }
    sim::RecordAfterCrash(options.out_dir);  // the compare folder's own marker, after its runs'
  };
  return Isolated(
      [&] {
        if (flags.sweep) {
          const auto cells = sim::RunWeightSweep(scenario, options);
          if (!flags.run.quiet) PrintSweep(std::cout, scenario, cells, options.out_dir);
          return kExitOk;
        }
        const auto results = sim::RunComparison(scenario, options);
        if (!flags.run.quiet) PrintComparison(std::cout, scenario, results, options.out_dir, flags.run.plant);
        bool clean = true;
        for (const sim::RunSummary& result : results) {
          PrintHealthWarnings(std::cerr, result, result.method + ": ");
          clean = clean && result.health.clean();
        }
        if (!flags.run.no_render) RenderAndReport(options.out_dir, flags.run.quiet, flags.run.figure_formats);
        return flags.run.strict && !clean ? kExitUnhealthy : kExitOk;
      },
      after_crash);
}

int ValidateCommand(const std::string& file, bool no_network_check, const std::vector<std::string>& sets) {
  const Scenario scenario = LoadScenario(file, LoadOptions(no_network_check, sets));
  std::cout << file << ": ok (" << scenario.name << ", " << scenario.steps << " steps of " << scenario.step_length_s
            << " s, " << VehicleIds(scenario).size() << " vehicles)\n";
  return kExitOk;
}

namespace {

// A word for a POSIX shell: as it is when it holds nothing the shell would
// split or expand, else in single quotes.
std::string ShellWord(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-.,/:=+@%") == std::string::npos;
  if (plain) return word;
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

int SumoArgsCommand(const RunFlags& flags, int port) {
  const Scenario scenario = LoadWithOverrides(flags);
  sim::SumoPlantOptions plant;
  plant.out_dir = std::filesystem::absolute(OutDir(flags, scenario, flags.method));
  // The server writes fcd.xml and sumo.log there before tandem connects.
  std::error_code error;
  std::filesystem::create_directories(plant.out_dir, error);
  if (error)
    throw InputError("--out " + plant.out_dir.string() + ": cannot create the folder (" + error.message() + ")");
  const sim::SumoOptions options = sim::SumoOptionsFor(scenario, plant);
  std::cout << "sumo";
  for (const std::string& arg : sim::SumoArguments(options)) std::cout << ' ' << ShellWord(arg);
  std::cout << " --remote-port " << port << '\n';
  return kExitOk;
}

int InitCommand(const InitFlags& flags) {
  if (flags.network_file.empty() == flags.sumocfg_file.empty()) {
    throw InputError("init: expected --net FILE.net.xml or --sumocfg FILE.sumocfg");
  }
  const std::filesystem::path net = flags.network_file.empty() ? flags.sumocfg_file : flags.network_file;
  std::string stem = net.filename().string();
  if (const auto dot = stem.find('.'); dot != std::string::npos) stem.resize(dot);
  const std::filesystem::path out =
      flags.out_file.empty() ? std::filesystem::path(stem + ".yaml") : std::filesystem::path(flags.out_file);
  if (std::filesystem::exists(out) && !flags.force) {
    throw InputError(out.string() + " exists; choose another --out or add --force");
  }
  StarterOptions options{flags.network_file, flags.sumocfg_file, out, flags.vehicles,
                         flags.name.empty() ? stem : flags.name};
  const std::string yaml = StarterScenarioYaml(options);
  try {
    WriteFileAtomically(out, yaml);
  } catch (const RuntimeFailure& failure) {
    throw InputError(out.string() + ": cannot write the scenario (" + failure.what() + ")");
  }
  // What init writes must load: a failure here is Tandem's bug, said as such.
  try {
    const Scenario scenario = LoadScenario(out);
    std::cout << "wrote " << out.string() << ": " << scenario.name << ", " << VehicleIds(scenario).size()
              << " vehicles on " << scenario.sumo.route_edges.size() << " edges, " << scenario.steps << " steps\n"
              << "next: tandem run " << out.string() << "\n";
  } catch (const InputError& error) {
    throw RuntimeFailure(std::string("tandem init wrote a scenario that does not load (please report): ") +
                         error.what());
  }
  return kExitOk;
}

int RenderCommand(const std::string& dir, const std::string& figure_formats) {
  RenderAndReport(dir, false, figure_formats);
  return kExitOk;
}

int ReportCommand(const std::string& dir) {
  const std::vector<std::filesystem::path> pages = render::WriteHtmlReport(dir);
  RecordPages(pages);
  std::cout << "wrote " << pages.front().string()
            << (pages.size() > 1 ? " and " + std::to_string(pages.size() - 1) + " more pages" : std::string()) << "\n";
  return kExitOk;
}

int ExitCodeOf(const std::function<int()>& command) {
  try {
    return command();
  } catch (const InputError& error) {
    std::cerr << "tandem: " << error.what() << '\n';
    return kExitInput;
  } catch (const sim::Interrupted& interrupted) {
    std::cerr << "tandem: " << interrupted.what() << "; summary.json says completed: false\n";
    return 128 + interrupted.signal();
  } catch (const RuntimeFailure& error) {
    std::cerr << "tandem: " << error.what() << '\n';
    return kExitRuntime;
  } catch (const std::exception& error) {
    std::cerr << "tandem: internal error: " << error.what() << '\n';
    return kExitRuntime;
  }
}

}  // namespace tandem::app
