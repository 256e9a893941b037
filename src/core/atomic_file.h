#pragma once

#include <filesystem>
#include <string>

namespace tandem {

// Writes `content` to `path` so that the file is either whole or absent
// (docs/reliability.md "Writes that cannot lie"): to a temporary file beside
// it, flushed to the disk, checked, then renamed into place. On any failure
// (a full disk, a missing folder) the temporary file is removed, `path` is
// left as it was, and a RuntimeFailure names the file and the cause.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

// The one-line reason of the last failed system call, as "No space left on
// device"; "unknown error" where errno says nothing.
std::string LastSystemError();

}  // namespace tandem
