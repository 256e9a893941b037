#include <libsumo/libtraci.h>

#include <csignal>

#include "core/number_format.h"
#include "sim/sumo_backend.h"
#include "sim/sumo_backend_impl.inc"

namespace tandem::sim {

std::unique_ptr<SumoBackend> MakeTraciBackend(int port, const std::string& host) {
  // A server that dies mid-run closes the socket; writing to it must fail
  // with an error that we report, not kill Tandem with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  constexpr int kConnectRetries = 20;  // about ten seconds for a server still starting up
  libtraci::Simulation::init(port, kConnectRetries, host);
  return std::make_unique<ApiBackend>();
}

}  // namespace tandem::sim
