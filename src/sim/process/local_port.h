#pragma once

namespace tandem::sim {

// Whether this machine has a socket listening on TCP `port`, read from the
// kernel's tables: a probe connection would use up the one client a SUMO
// server accepts.
bool PortIsListening(int port);

// A TCP port that was free a moment ago (the kernel's pick for port 0), for
// a sumo-gui that Tandem starts itself.
int FreeLocalPort();

}  // namespace tandem::sim
