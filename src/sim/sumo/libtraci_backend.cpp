#include <libsumo/libtraci.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <thread>

#include "core/errors.h"
#include "core/number_format.h"
#include "sim/process/local_port.h"
#include "sim/sumo/sumo_backend.h"
#include "sim/sumo/sumo_backend_impl.inc"

namespace tandem::sim {
namespace {

// The TraCI backend: the API's, and sumo-gui's view.
class TraciBackend final : public ApiBackend {
 public:
  void GuiTrack(const std::string& vehicle_id) override {
    api::GUI::trackVehicle(DEFAULT_VIEW, vehicle_id);
    api::GUI::setZoom(DEFAULT_VIEW, 12000.0);
  }
  void GuiScreenshot(const std::string& file) override { api::GUI::screenshot(DEFAULT_VIEW, file); }
};

bool IsLocalHost(const std::string& host) { return host == "localhost" || host.rfind("127.", 0) == 0 || host == "::1"; }

}  // namespace

std::unique_ptr<SumoBackend> MakeTraciBackend(int port, const std::string& host) {
  // A server that dies mid-run closes the socket; writing to it must fail
  // with an error that we report, not kill Tandem with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  if (IsLocalHost(host)) {
    // A server still starting up gets a few seconds to listen; nothing
    // there is one clear error, not libtraci's retries.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!PortIsListening(port)) {
      if (std::chrono::steady_clock::now() > deadline) {
        throw SumoUnavailable("no SUMO server at " + host + ":" + std::to_string(port) +
                              " (nothing listens there; start sumo or sumo-gui with the options of "
                              "`tandem sumo-args` first)");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  constexpr int kConnectRetries = 20;  // a remote server still starting up: about ten seconds
  libtraci::Simulation::init(port, kConnectRetries, host);
  return std::make_unique<TraciBackend>();
}

}  // namespace tandem::sim
