#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tandem::sim {

// What a command may do to the folder it writes into.
struct RunFolderOptions {
  // Write even where the folder holds files that no finished Tandem command
  // can be shown to have written. Those files are kept; only outputs of the
  // same name are replaced. Refused for a folder in `protected_paths`' way.
  bool force{false};
  // Entries to leave in place, whoever wrote them (a TraCI server's own
  // fcd.xml and sumo.log).
  std::vector<std::string> keep;
  // Files whose folders, and every folder above them, a run never writes
  // into with --force: the scenario, its network, the executable. `/`,
  // $HOME, a repository root and the current folder with its parents are
  // always protected.
  std::vector<std::filesystem::path> protected_paths;
  // The command that writes ("run", "compare", "sweep", "network"): a
  // folder another command wrote is refused without `force`.
  std::string command;
};

// An output folder, held for one command (docs/reliability.md "Run folders"):
// - it is created if missing; a path that names a file, lies under a file,
//   or cannot be written is an InputError;
// - Tandem deletes only what it wrote: the marker `.tandem-run` lists every
//   file a finished command wrote (and every sub-folder with a marker of its
//   own), and the next command into the folder removes exactly those;
// - anything else (a user's file, the outputs of a command that was killed
//   before it could list them) makes the command fail with an InputError
//   that names the files, unless `force`, which keeps them;
// - a lock (`.tandem.lock`, flock, released by the kernel when its holder
//   dies) makes a second concurrent command into the same folder fail at once.
// When the folder is released, the marker lists what the command wrote.
class RunFolder {
 public:
  RunFolder(const std::filesystem::path& dir, const RunFolderOptions& options);
  ~RunFolder();
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;

 private:
  std::filesystem::path dir_;
  int lock_fd_{-1};
  std::vector<std::string> kept_;  // relative paths of what was there and is not Tandem's
  std::string command_;
  std::filesystem::file_time_type started_;  // a kept file written since was replaced by this command
};

// Why --force may not write into `dir`: it is `/`, $HOME, a repository
// root, the current folder or one above it, or holds one of
// `protected_paths`; nothing where it may.
std::optional<std::string> ForceRefusal(const std::filesystem::path& dir,
                                        const std::vector<std::filesystem::path>& protected_paths);

// Adds files written into `dir` after its command released it (the plots
// and videos of `tandem render`) to the marker of `dir`, so that the next
// command removes them too. Does nothing where `dir` has no marker.
void RecordWrittenFiles(const std::filesystem::path& dir, const std::vector<std::filesystem::path>& files);

// After the command's process died (an abort inside SUMO) while `dir` was
// its folder: lists what it wrote (every file that is not a kept one, or
// that was written since the marker), so that the next command removes them
// like a finished command's. Does nothing where the marker is finished.
void RecordAfterCrash(const std::filesystem::path& dir);

// The name of the marker file that says "a Tandem command wrote this folder".
constexpr const char* kRunMarker = ".tandem-run";

}  // namespace tandem::sim
