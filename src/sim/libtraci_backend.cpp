#include <libsumo/libtraci.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "core/errors.h"
#include "core/number_format.h"
#include "sim/sumo_backend.h"
#include "sim/sumo_backend_impl.inc"

namespace tandem::sim {
namespace {

// Whether this machine has a socket listening on `port`, from the kernel's
// tables: a probe connection would use up the one client a SUMO server
// accepts.
bool ListeningLocally(int port) {
  char wanted[8];
  std::snprintf(wanted, sizeof wanted, ":%04X", port);
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // the header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state;
      fields >> slot >> local >> remote >> state;
      if (state == "0A" && local.size() >= 5 && local.compare(local.size() - 5, 5, wanted) == 0) return true;
    }
  }
  return false;
}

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
    while (!ListeningLocally(port)) {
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
  return std::make_unique<ApiBackend>();
}

}  // namespace tandem::sim
