#include <libsumo/libtraci.h>

#include <algorithm>
#include <csignal>
#include <optional>
#include <string>

#include "core/number_format.h"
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

}  // namespace

std::unique_ptr<SumoBackend> MakeTraciBackend(int relay_port) {
  // A server that dies mid-run closes the socket; writing to it must fail
  // with an error that we report, not kill Tandem with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  libtraci::Simulation::init(relay_port, 0, "127.0.0.1");
  return std::make_unique<TraciBackend>();
}

}  // namespace tandem::sim
