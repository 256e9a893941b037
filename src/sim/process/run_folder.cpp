#include "sim/process/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <system_error>

#include "core/errors.h"

namespace tandem::sim {
namespace {

constexpr const char* kLockFile = ".tandem.lock";

// An earlier run: Tandem's marker, or the files every earlier version wrote.
bool IsTandemFolder(const std::filesystem::path& dir) {
  for (const char* name : {kRunMarker, "summary.json", "comparison.json", "sweep.json"}) {
    if (std::filesystem::exists(dir / name)) return true;
  }
  return false;
}

void Create(const std::filesystem::path& dir) {
  std::error_code error;
  if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error)) {
    throw InputError("--out " + dir.string() + ": names a file; expected a folder for the run's outputs");
  }
  std::filesystem::create_directories(dir, error);
  if (error) throw InputError("--out " + dir.string() + ": cannot create the folder (" + error.message() + ")");
}

int Lock(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / kLockFile;
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError("--out " + dir.string() + ": cannot write in the folder (" + std::strerror(errno) + ")");
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw InputError("--out " + dir.string() + ": another tandem run is writing into this folder; expected a " +
                     "folder of its own for each concurrent run");
  }
  return fd;
}

}  // namespace

RunFolder::RunFolder(const std::filesystem::path& dir, bool force, const std::vector<std::string>& keep) : dir_(dir) {
  Create(dir);
  lock_fd_ = Lock(dir);
  std::vector<std::filesystem::path> entries;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name == kLockFile || std::find(keep.begin(), keep.end(), name) != keep.end()) continue;
    entries.push_back(entry.path());
  }
  if (!entries.empty() && !force && !IsTandemFolder(dir)) {
    ::close(lock_fd_);
    throw InputError("--out " + dir.string() + ": the folder holds files that no tandem run wrote (" +
                     entries.front().filename().string() + ", ...); expected an empty folder or an earlier run " +
                     "(--force replaces anything)");
  }
  std::error_code error;
  for (const auto& path : entries) std::filesystem::remove_all(path, error);
  std::ofstream(dir / kRunMarker) << "written by tandem; the folder is replaced whole by the next run into it\n";
}

RunFolder::~RunFolder() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

}  // namespace tandem::sim
