#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace tandem::sim {

// An output folder, held for one run (docs/reliability.md):
// - it is created if missing; a path that names a file, lies under a file,
//   or cannot be written is an InputError;
// - a non-empty folder that is not an earlier Tandem run is refused unless
//   `force`; an earlier run is emptied first, so outputs never mix;
// - a lock (`.tandem.lock`, flock) makes a second concurrent run into the
//   same folder fail at once with an InputError;
// - `keep` names files to leave in place (a TraCI server's own outputs).
class RunFolder {
 public:
  RunFolder(const std::filesystem::path& dir, bool force, const std::vector<std::string>& keep = {});
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

 private:
  std::filesystem::path dir_;
  int lock_fd_{-1};
};

// The name of the marker file that says "a Tandem run wrote this folder".
constexpr const char* kRunMarker = ".tandem-run";

}  // namespace tandem::sim
