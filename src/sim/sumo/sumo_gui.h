#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace tandem::sim {

// A sumo-gui that Tandem starts itself for `tandem run --gui`: with SUMO's
// options for the run, a free --remote-port, --start (the GUI would wait
// for a click otherwise) and --quit-on-end. The constructor returns once it
// listens; the destructor waits for it to quit, and ends it if it does not.
class SumoGuiProcess {
 public:
  explicit SumoGuiProcess(const std::vector<std::string>& sumo_arguments);
  ~SumoGuiProcess();
  SumoGuiProcess(const SumoGuiProcess&) = delete;
  SumoGuiProcess& operator=(const SumoGuiProcess&) = delete;

  int port() const { return port_; }

 private:
  pid_t pid_{-1};
  int port_{0};
};

}  // namespace tandem::sim
