#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

// The tandem subcommands, behind the command line's parsing (main.cpp).
// Exit codes mean one thing each (docs/reliability.md): 0 success; 1 a
// failure no input check could foresee (a SUMO crash, a lost connection);
// 2 bad input or usage; 3 under --strict, a run whose health block is not
// clean; 128 + the signal for SIGINT (130) and SIGTERM (143).
namespace tandem::app {

constexpr int kExitOk = 0;
constexpr int kExitRuntime = 1;
constexpr int kExitInput = 2;
constexpr int kExitUnhealthy = 3;

struct RunFlags {
  std::string scenario_file;
  std::string method{"predicted"};
  std::string out_dir;
  std::optional<std::uint64_t> seed;
  std::optional<int> traci_port;
  std::string traci_host{"localhost"};
  double traci_timeout_s{60.0};
  double traci_connect_timeout_s{10.0};
  bool no_render{false};
  bool quiet{false};
  bool force{false};
  bool strict{false};  // exit 3 when a run's health block is not clean
  bool no_network_check{false};
  std::optional<int> max_steps;  // run only the first N steps of the scenario
  std::string plant{"sumo"};
  std::string qp_backend{"dense"};
  std::vector<std::string> set;               // --set PATH=VALUE, in order
  bool gui{false};                            // run: sumo-gui over TraCI
  int threads{0};                             // vehicles deciding at once; 0: the machine's cores
  std::string gui_screenshot;                 // run --gui: a PNG of the view half-way
  std::string figure_formats{"png,svg,pdf"};  // --format: the files each figure is written as
  std::vector<std::string> command_line;      // argv, for provenance.json
};

struct InitFlags {
  std::string network_file;
  std::string sumocfg_file;  // instead of network_file: a user's SUMO configuration
  int vehicles{3};
  std::string out_file;
  std::string name;
  bool force{false};
};

// tandem init: writes a starter scenario for a SUMO network and validates it.
int InitCommand(const InitFlags& flags);

struct CompareFlags {
  RunFlags run;
  bool sweep{false};
  std::vector<std::string> methods;
};

int RunCommand(const RunFlags& flags);
int NetworkCommand(const RunFlags& flags);
int CompareCommand(const CompareFlags& flags);
int ValidateCommand(const std::string& file, bool no_network_check, const std::vector<std::string>& sets);
int SumoArgsCommand(const RunFlags& flags, int port);
int RenderCommand(const std::string& dir, const std::string& figure_formats);
// DIR/index.html (render/html_report.h) for a run, compare or campaign folder.
int ReportCommand(const std::string& dir);

// Runs a command and turns what it throws into a message on stderr and the
// exit code that the kind of failure has.
int ExitCodeOf(const std::function<int()>& command);

}  // namespace tandem::app
