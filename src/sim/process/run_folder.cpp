#include "sim/process/run_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include "core/atomic_file.h"
#include "core/errors.h"

namespace tandem::sim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLockFile = ".tandem.lock";
constexpr const char* kManifestHeader = "tandem-folder 2";
constexpr std::size_t kNamedInAnError = 5;

// What a marker says. A command that has not finished lists nothing it
// wrote: whatever it left is nobody's for sure.
struct Manifest {
  bool finished{false};
  std::string command;            // "run", "compare", ...: empty in an older marker
  std::set<std::string> files;    // relative paths of the files it wrote
  std::set<std::string> runs;     // sub-folders with a marker of their own, "name/"
  std::vector<std::string> kept;  // what was there and is not Tandem's
  fs::file_time_type written;     // when the marker was last written
};

// Nothing where there is no marker; an unfinished one for a marker of an
// older Tandem (which replaced folders whole, and so listed nothing).
std::optional<Manifest> ReadManifest(const fs::path& dir) {
  std::ifstream in(dir / kRunMarker);
  if (!in) return std::nullopt;
  Manifest manifest;
  std::error_code error;
  manifest.written = fs::last_write_time(dir / kRunMarker, error);
  std::string line;
  if (!std::getline(in, line) || line != kManifestHeader) return manifest;
  while (std::getline(in, line)) {
    const auto space = line.find(' ');
    if (space == std::string::npos) continue;
    const std::string kind = line.substr(0, space), path = line.substr(space + 1);
    if (kind == "state") manifest.finished = path == "finished";
    if (kind == "command") manifest.command = path;
    if (kind == "file") manifest.files.insert(path);
    if (kind == "run") manifest.runs.insert(path);
    if (kind == "kept") manifest.kept.push_back(path);
  }
  if (!manifest.finished) {
    manifest.files.clear();
    manifest.runs.clear();
  }
  return manifest;
}

// Written whole or not at all (a marker is never half written).
void WriteManifest(const fs::path& dir, const Manifest& manifest) {
  std::ostringstream out;
  out << kManifestHeader << "\n# Written by tandem: the files it wrote into this folder. The next tandem command\n"
      << "# into the folder removes exactly these; anything else is left alone.\n"
      << "state " << (manifest.finished ? "finished" : "writing") << "\n";
  if (!manifest.command.empty()) out << "command " << manifest.command << "\n";
  for (const std::string& path : manifest.kept) out << "kept " << path << "\n";
  for (const std::string& path : manifest.runs) out << "run " << path << "\n";
  for (const std::string& path : manifest.files) out << "file " << path << "\n";
  WriteFileAtomically(dir / kRunMarker, out.str());
}

// A folder's entries sorted into what a finished Tandem command listed and
// what it did not. Paths are relative to the folder that is being cleaned.
struct Contents {
  std::vector<fs::path> owned_files;  // to remove
  std::vector<fs::path> owned_dirs;   // to remove once empty, deepest first
  std::vector<std::string> foreign;   // to keep
};

void Collect(const fs::path& root, const fs::path& sub, const std::optional<Manifest>& manifest,
             const std::vector<std::string>& keep, Contents& contents);

// A sub-folder with a marker of its own, cleaned by that marker.
void CollectRun(const fs::path& root, const fs::path& sub, Contents& contents) {
  const std::optional<Manifest> manifest = ReadManifest(root / sub);
  Contents inner;
  Collect(root / sub, {}, manifest, {}, inner);
  for (const fs::path& p : inner.owned_files) contents.owned_files.push_back(sub / p);
  for (const fs::path& p : inner.owned_dirs) contents.owned_dirs.push_back(sub / p);
  for (const std::string& p : inner.foreign) contents.foreign.push_back((sub / p).string());
  contents.owned_dirs.push_back(sub);
}

void Collect(const fs::path& root, const fs::path& sub, const std::optional<Manifest>& manifest,
             const std::vector<std::string>& keep, Contents& contents) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(root / sub, error)) {
    const std::string name = entry.path().filename().string();
    const fs::path relative = sub / name;
    // A kept entry (a TraCI server's fcd.xml) is the earlier run's, and goes,
    // when that run listed it and nothing has written it since.
    if (sub.empty() && std::find(keep.begin(), keep.end(), name) != keep.end()) {
      std::error_code time_error;
      const bool earlier_runs = manifest && manifest->files.count(name) > 0 &&
                                entry.last_write_time(time_error) <= manifest->written && !time_error;
      if (earlier_runs) contents.owned_files.push_back(relative);
      continue;
    }
    if (sub.empty() && (name == kLockFile || name == kRunMarker)) {
      if (manifest) contents.owned_files.push_back(relative);
      continue;
    }
    // What an interrupted atomic write leaves (core/atomic_file.h, render's
    // video) is Tandem's by its name.
    const bool leftover = name.size() > 8 && (name.ends_with(".partial") || name.ends_with(".partial.mp4"));
    const bool listed = manifest && (manifest->files.count(relative.string()) > 0 || leftover);
    if (entry.is_directory(error) && !entry.is_symlink(error)) {
      if (manifest && manifest->runs.count(relative.string() + "/") > 0) {
        CollectRun(root, relative, contents);
        continue;
      }
      const std::size_t foreign_before = contents.foreign.size(), owned_before = contents.owned_files.size();
      Collect(root, relative, manifest, keep, contents);
      const bool empty_and_unknown =
          foreign_before == contents.foreign.size() && owned_before == contents.owned_files.size();
      if (empty_and_unknown) contents.foreign.push_back(relative.string() + "/");
      if (owned_before != contents.owned_files.size()) contents.owned_dirs.push_back(relative);
      continue;
    }
    if (listed) {
      contents.owned_files.push_back(relative);
    } else {
      contents.foreign.push_back(relative.string());
    }
  }
  if (error) throw InputError("--out " + (root / sub).string() + ": cannot read the folder (" + error.message() + ")");
}

void Create(const fs::path& dir) {
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error)) {
    throw InputError("--out " + dir.string() + ": names a file; expected a folder for the run's outputs");
  }
  fs::create_directories(dir, error);
  if (error) throw InputError("--out " + dir.string() + ": cannot create the folder (" + error.message() + ")");
}

int Lock(const fs::path& dir) {
  const fs::path path = dir / kLockFile;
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

std::string Listed(const std::vector<std::string>& paths) {
  std::string text;
  for (std::size_t i = 0; i < paths.size() && i < kNamedInAnError; ++i) text += (i ? ", " : "") + paths[i];
  if (paths.size() > kNamedInAnError) text += ", and " + std::to_string(paths.size() - kNamedInAnError) + " more";
  return text;
}

fs::path Canonical(const fs::path& path) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(path, error), error);
  return error ? path : canonical;
}

// `dir` is `path` or one of the folders above it.
bool Contains(const fs::path& dir, const fs::path& path) {
  const fs::path relative = path.lexically_relative(dir);
  return !relative.empty() && *relative.begin() != "..";
}

}  // namespace

std::optional<std::string> ForceRefusal(const fs::path& dir, const std::vector<fs::path>& protected_paths) {
  const fs::path folder = Canonical(dir);
  if (folder == folder.root_path()) return "it is the file system's root";
  if (const char* home = std::getenv("HOME"); home && *home && folder == Canonical(home)) {
    return "it is your home folder";
  }
  std::error_code error;
  if (fs::exists(folder / ".git", error)) return "it is the root of a repository";
  if (Contains(folder, Canonical(fs::current_path(error)))) return "it holds the current folder";
  for (const fs::path& path : protected_paths) {
    if (!path.empty() && Contains(folder, Canonical(path))) return "it holds " + path.string();
  }
  return std::nullopt;
}

namespace {

void Remove(const fs::path& dir, const Contents& contents) {
  std::error_code error;
  for (const fs::path& p : contents.owned_files) {
    if (p == kLockFile || p == kRunMarker) continue;  // ours now
    fs::remove(dir / p, error);
    if (error) {
      throw InputError("--out " + dir.string() + ": cannot remove " + p.string() + ", written by an earlier run (" +
                       error.message() + ")");
    }
  }
  for (const fs::path& p : contents.owned_dirs) {
    if (fs::is_empty(dir / p, error)) fs::remove(dir / p, error);
  }
}

// Every file under `dir` that is not in `kept` (unless written since
// `started`: an output of the same name replaced it), with sub-folders that
// hold a marker of their own as runs.
Manifest Written(const fs::path& dir, const fs::path& sub, const std::set<std::string>& kept,
                 fs::file_time_type started, Manifest manifest) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir / sub, error)) {
    const std::string name = entry.path().filename().string();
    const fs::path relative = sub / name;
    if (sub.empty() && (name == kLockFile || name == kRunMarker)) continue;
    if (kept.count(relative.string() + "/") > 0) continue;
    if (entry.is_directory(error) && !entry.is_symlink(error)) {
      if (fs::exists(entry.path() / kRunMarker, error)) {
        manifest.runs.insert(relative.string() + "/");
      } else {
        manifest = Written(dir, relative, kept, started, std::move(manifest));
      }
      continue;
    }
    const bool replaced = entry.is_regular_file(error) && entry.last_write_time(error) >= started;
    if (kept.count(relative.string()) > 0 && !replaced) continue;
    manifest.files.insert(relative.string());
  }
  return manifest;
}

}  // namespace

RunFolder::RunFolder(const fs::path& dir, const RunFolderOptions& options)
    : dir_(dir), started_(fs::file_time_type::clock::now()) {
  // Before anything is created or locked: --force writes nothing there.
  if (options.force) {
    if (const auto why = ForceRefusal(dir, options.protected_paths)) {
      throw InputError("--out " + dir.string() + ": refused with --force, since " + *why +
                       "; expected a folder for the run's outputs (without --force, an earlier run's folder is "
                       "emptied of what it wrote)");
    }
  }
  Create(dir);
  const bool had_lock_file = fs::exists(dir / kLockFile);
  lock_fd_ = Lock(dir);
  try {
    const std::optional<Manifest> earlier = ReadManifest(dir);
    // A folder written by another command is not replaced by accident
    // (`tandem run` into a compare's folder).
    const bool other_command = earlier && earlier->finished && !earlier->command.empty() && !options.command.empty() &&
                               earlier->command != options.command;
    if (other_command && !options.force) {
      throw InputError("--out " + dir.string() + ": holds the outputs of `tandem " + earlier->command +
                       "`; expected a folder of `tandem " + options.command +
                       "`'s own: choose another --out, or add --force to replace them");
    }
    Contents contents;
    Collect(dir, {}, earlier, options.keep, contents);
    if (!contents.foreign.empty() && !options.force) {
      throw InputError("--out " + dir.string() + ": the folder holds files that no finished tandem command wrote (" +
                       Listed(contents.foreign) +
                       "); expected an empty folder or an earlier run's. Tandem deletes only what it wrote: move "
                       "them, choose another --out, or add --force to write beside them (they are kept)");
    }
    Remove(dir, contents);
    kept_ = contents.foreign;
    Manifest writing;
    writing.command = command_ = options.command;
    writing.kept = kept_;
    WriteManifest(dir, writing);
  } catch (...) {
    // A refused folder is left as it was found: without a lock file of ours.
    if (!had_lock_file) ::unlink((dir / kLockFile).c_str());
    ::close(lock_fd_);
    throw;
  }
}

namespace {

// The marker of a command that is done: what it wrote, and what it kept
// and did not replace.
void WriteFinished(const fs::path& dir, const std::vector<std::string>& kept, fs::file_time_type started,
                   const std::string& command) {
  Manifest finished = Written(dir, {}, std::set<std::string>(kept.begin(), kept.end()), started, Manifest{});
  finished.finished = true;
  finished.command = command;
  for (const std::string& path : kept) {
    if (finished.files.count(path) == 0) finished.kept.push_back(path);
  }
  WriteManifest(dir, finished);
}

}  // namespace

RunFolder::~RunFolder() {
  try {
    WriteFinished(dir_, kept_, started_, command_);
  } catch (...) {
    // The marker stays "writing": the next command keeps what this one left.
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void RecordAfterCrash(const fs::path& dir) {
  const std::optional<Manifest> manifest = ReadManifest(dir);
  if (!manifest || manifest->finished) return;
  std::error_code error;
  const fs::file_time_type started = fs::last_write_time(dir / kRunMarker, error);
  if (error) return;
  WriteFinished(dir, manifest->kept, started, manifest->command);
}

void RecordWrittenFiles(const fs::path& dir, const std::vector<fs::path>& files) {
  std::optional<Manifest> manifest = ReadManifest(dir);
  if (!manifest || !manifest->finished) return;
  for (const fs::path& file : files) {
    const fs::path relative = file.lexically_relative(dir);
    if (!relative.empty() && *relative.begin() != "..") manifest->files.insert(relative.string());
  }
  WriteManifest(dir, *manifest);
}

}  // namespace tandem::sim
