// The tandem command line: parsing and dispatch only (commands.h does the
// work). Exit codes: docs/reliability.md and commands.h.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "app/campaign_command.h"
#include "app/commands.h"
#include "control/method.h"
#include "control/qp/qp_solver.h"
#include "core/errors.h"
#include "core/version.h"
#include "render/figure_file.h"

namespace {

using tandem::app::CompareFlags;
using tandem::app::kExitInput;
using tandem::app::kExitOk;
using tandem::app::RunFlags;

void AddSetOption(CLI::App& command, std::vector<std::string>& sets) {
  command.add_option("--set", sets, "Replace a scenario field: PATH=VALUE, e.g. control.weights.input=1 (repeatable)")
      ->take_all()
      ->allow_extra_args(false);
}

// --format png,svg,pdf: the files each figure is written as.
void AddFormatOption(CLI::App& command, std::string& formats) {
  command
      .add_option("--format", formats,
                  "The files each figure is written as: png, svg and pdf, comma-separated (default: all three)")
      ->capture_default_str()
      ->check(CLI::Validator(
          [](const std::string& value) {
            return tandem::render::ParseFigureFormats(value)
                       ? std::string()
                       : "expected png, svg and pdf, comma-separated (e.g. png,pdf), got '" + value + "'";
          },
          "FORMATS"));
}

void AddRunFlags(CLI::App& command, RunFlags& flags) {
  command.add_option("SCENARIO", flags.scenario_file, "Scenario file (YAML, see docs/scenario.md)")->required();
  command.add_option("--out", flags.out_dir,
                     "Output folder (default: out/<scenario name>/ and the command's own folder: <method>/ for "
                     "run and sumo-args, compare/, network/)");
  command.add_option("--seed", flags.seed, "Seed, overriding the scenario's");
  command.add_option("--max-steps", flags.max_steps, "Run only the first N steps of the scenario")
      ->check(CLI::PositiveNumber);
  command.add_flag("--no-network-check", flags.no_network_check,
                   "Skip checking the scenario against its SUMO network (for a network the check misreads)");
  AddSetOption(command, flags.set);
}

// Only where vehicles decide: run and compare (not network or sumo-args).
void AddThreadsOption(CLI::App& command, RunFlags& flags) {
  command
      .add_option("--threads", flags.threads,
                  "Vehicles that decide at once, and R-PNC's flows solved at once (default 0: the machine's "
                  "cores; with the dense QP solver, the default; outputs byte-identical to one thread's)")
      ->check(CLI::Range(0, 256));
}

void AddOutputFlags(CLI::App& command, RunFlags& flags) {
  command.add_flag("--force", flags.force,
                   "Write into a folder that holds files no tandem command wrote, keeping them (an earlier run's "
                   "own files are always replaced; never /, $HOME, a repository root or a folder above this one)");
  command.add_flag("--quiet", flags.quiet, "Print nothing but errors and health warnings; no progress bar");
  command.add_flag("--strict", flags.strict,
                   "Exit with code 3 when a run's health is not clean (collisions, emergency brakes, SUMO "
                   "interventions, teleports, speed clamps, a stalled leader: summary.json's health block)");
}

// Every subcommand's flags, filled in by CLI11.
struct Commands {
  RunFlags run, network, sumo;
  CompareFlags compare;
  std::string render_dir;
  std::string render_formats{"png,svg,pdf"};
  std::string report_dir;
  std::string validate_file;
  bool validate_no_network_check{false};
  std::vector<std::string> validate_sets;
  int sumo_port{8813};
  CLI::App* run_command{};
  CLI::App* network_command{};
  CLI::App* compare_command{};
  CLI::App* render_command{};
  CLI::App* report_command{};
  CLI::App* validate_command{};
  CLI::App* sumo_command{};
  tandem::app::InitFlags init;
  CLI::App* init_command{};
  tandem::app::CampaignFlags campaign;
  std::string campaign_report_dir;
  std::string campaign_report_formats{"png,svg,pdf"};
  std::string campaign_report_by;
  CLI::App* campaign_command{};
  CLI::App* campaign_report_command{};
};

void AddCampaignCommand(CLI::App& app, Commands& c) {
  CLI::App* campaign = c.campaign_command = app.add_subcommand(
      "campaign", "Run many runs of one scenario (methods x seeds x a grid) into SQLite; see docs/campaigns.md");
  campaign->add_option("CAMPAIGN", c.campaign.file, "Campaign file (YAML, see docs/campaigns.md)");
  campaign->add_option("--out", c.campaign.out_dir, "Campaign folder (default: out/campaigns/<name>)");
  campaign
      ->add_option("--jobs", c.campaign.jobs,
                   "Runs at once on this machine (default: the number of cores; "
                   "1 per rank under mpirun)")
      ->check(CLI::Range(1, 1024));
  campaign->add_flag("--resume", c.campaign.resume, "Continue the campaign in the folder: run only what it lacks");
  campaign->add_flag("--force", c.campaign.force, "Replace the campaign the folder holds");
  campaign->add_flag("--quiet", c.campaign.quiet, "Print nothing but errors; no progress bar");
  AddFormatOption(*campaign, c.campaign.figure_formats);
  c.campaign_report_command =
      campaign->add_subcommand("report", "Statistics, report.csv, runs.csv and plots of a campaign folder");
  c.campaign_report_command->add_option("DIR", c.campaign_report_dir, "A folder that tandem campaign wrote")
      ->required();
  AddFormatOption(*c.campaign_report_command, c.campaign_report_formats);
  c.campaign_report_command->add_option(
      "--by", c.campaign_report_by,
      "Pool the variants by the value of one grid path (and all of them last), e.g. network.channel.p_success_good; "
      "writes report_by.csv beside report.csv");
}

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
  run->add_option("--traci-timeout", c.run.traci_timeout_s,
                  "Seconds a TraCI call may wait for the server's reply before the run ends")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 86400.0));
  run->add_option("--traci-connect-timeout", c.run.traci_connect_timeout_s,
                  "Seconds to keep trying to connect to the TraCI server (one that is still starting up refuses)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 86400.0));
  run->add_flag("--gui", c.run.gui, "Start sumo-gui (with --start) and run in it over TraCI")->excludes("--traci");
  run->add_option("--screenshot", c.run.gui_screenshot, "With --gui: save sumo-gui's view half-way through, as a PNG")
      ->needs("--gui");
  run->add_flag("--no-render", c.run.no_render, "Do not draw plots and video at the end");
  AddFormatOption(*run, c.run.figure_formats);
  AddThreadsOption(*run, c.run);
  AddOutputFlags(*run, c.run);
}

void AddCompareCommand(CLI::App& app, Commands& c) {
  CLI::App* compare = c.compare_command =
      app.add_subcommand("compare", "Run every method on the same seed (SUMO or the model plant) and print the table");
  AddRunFlags(*compare, c.compare.run);
  compare->add_option("--plant", c.compare.run.plant, "Plant: sumo, or model (the exact vehicle model)")
      ->check(CLI::IsMember({"sumo", "model"}))
      ->capture_default_str();
  compare->add_option("--traci", c.compare.run.traci_port, "Connect with TraCI (as for run)")
      ->check(CLI::Range(1, 65535));
  compare->add_option("--qp", c.compare.run.qp_backend, "QP backend")
      ->check(CLI::IsMember(tandem::control::QpBackendNames()))
      ->capture_default_str();
  compare->add_option("--methods", c.compare.methods, "Methods to run (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(tandem::control::MethodNames()));
  compare->add_flag("--sweep-weights", c.compare.sweep,
                    "Repeat for input weight 0.01, 0.1, 1 and speed weight 0.1, 1 (docs/method.md 2.7)");
  compare->add_flag("--no-render", c.compare.run.no_render, "Do not draw plots and video at the end");
  AddFormatOption(*compare, c.compare.run.figure_formats);
  AddThreadsOption(*compare, c.compare.run);
  AddOutputFlags(*compare, c.compare.run);
}

void AddOtherCommands(CLI::App& app, Commands& c) {
  c.network_command =
      app.add_subcommand("network", "Run the communication realm alone (R-PNC), vehicles on straight scripted paths");
  AddRunFlags(*c.network_command, c.network);
  AddOutputFlags(*c.network_command, c.network);

  c.render_command = app.add_subcommand("render", "Draw the plots and video of a finished run or compare folder");
  c.render_command->add_option("RUN_DIR", c.render_dir, "A folder that tandem run or tandem compare wrote")->required();
  AddFormatOption(*c.render_command, c.render_formats);

  c.report_command = app.add_subcommand(
      "report", "Write DIR/index.html: one page with the summary, health, table, figures, video and files");
  c.report_command->add_option("DIR", c.report_dir, "A folder that tandem run, compare or campaign wrote")->required();

  c.validate_command = app.add_subcommand("validate", "Check a scenario file and exit 0, or 2 with the reason");
  c.validate_command->add_option("FILE", c.validate_file, "Scenario file")->required();
  c.validate_command->add_flag("--no-network-check", c.validate_no_network_check,
                               "Skip checking the scenario against its SUMO network");
  AddSetOption(*c.validate_command, c.validate_sets);

  c.sumo_command =
      app.add_subcommand("sumo-args", "Print the sumo command line that a TraCI server for this scenario needs");
  AddRunFlags(*c.sumo_command, c.sumo);
  c.sumo_command
      ->add_option("--method", c.sumo.method, "The method the run will use: names the default folder, as for run")
      ->check(CLI::IsMember(tandem::control::MethodNames()))
      ->capture_default_str();
  c.sumo_command->add_option("--port", c.sumo_port, "Remote port")->capture_default_str()->check(CLI::Range(1, 65535));
}

void AddInitCommand(CLI::App& app, Commands& c) {
  CLI::App* init = c.init_command =
      app.add_subcommand("init", "Write a starter scenario for your own SUMO network (see docs/tutorial.md)");
  CLI::Option* net = init->add_option("--net", c.init.network_file, "A SUMO network (.net.xml)");
  // One of the two (InitCommand says so when neither is given).
  init->add_option("--sumocfg", c.init.sumocfg_file,
                   "A SUMO configuration (.sumocfg) instead: its network, route files, begin and step length")
      ->excludes(net);
  init->add_option("--vehicles", c.init.vehicles, "Vehicles in the platoon")
      ->capture_default_str()
      ->check(CLI::Range(2, 200));
  init->add_option("--out", c.init.out_file, "Scenario file to write (default: <network name>.yaml)");
  init->add_option("--name", c.init.name, "Scenario name (default: the network's)");
  init->add_flag("--force", c.init.force, "Overwrite the scenario file if it exists");
}

int Dispatch(const Commands& c) {
  using namespace tandem::app;
  if (*c.init_command) return InitCommand(c.init);
  if (*c.run_command) return RunCommand(c.run);
  if (*c.validate_command) return ValidateCommand(c.validate_file, c.validate_no_network_check, c.validate_sets);
  if (*c.render_command) return RenderCommand(c.render_dir, c.render_formats);
  if (*c.report_command) return ReportCommand(c.report_dir);
  if (*c.network_command) return NetworkCommand(c.network);
  if (*c.compare_command) return CompareCommand(c.compare);
  if (*c.sumo_command) return SumoArgsCommand(c.sumo, c.sumo_port);
  if (*c.campaign_report_command)
    return CampaignReportCommand(c.campaign_report_dir, false, c.campaign_report_formats, c.campaign_report_by);
  if (*c.campaign_command) {
    if (c.campaign.file.empty())
      throw tandem::InputError("campaign: a CAMPAIGN file is required (or: campaign report DIR)");
    return CampaignCommand(c.campaign);
  }
  return kExitInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tandem: co-simulation of distributed MPC platoons over a scheduled cellular network"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("tandem ") + tandem::TandemVersion());
  Commands commands;
  AddRunCommand(app, commands);
  AddOtherCommands(app, commands);
  AddCompareCommand(app, commands);
  AddCampaignCommand(app, commands);
  AddInitCommand(app, commands);
  const std::vector<std::string> command_line(argv, argv + argc);
  commands.run.command_line = commands.compare.run.command_line = command_line;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitInput;
  }
  return tandem::app::ExitCodeOf([&] { return Dispatch(commands); });
}
