#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/errors.h"

namespace tandem {

std::string LastSystemError() { return errno != 0 ? std::strerror(errno) : "unknown error"; }

void WriteFileAtomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path temporary = path.string() + ".partial";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RuntimeFailure("cannot write " + path.string() + ": " + LastSystemError());
  const char* data = content.data();
  std::size_t left = content.size();
  bool ok = true;
  while (ok && left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0 && errno == EINTR) continue;
    ok = written > 0;
    if (ok) {
      data += written;
      left -= static_cast<std::size_t>(written);
    }
  }
  // A full disk may only show at the flush.
  ok = ok && ::fsync(fd) == 0;
  const std::string cause = ok ? "" : LastSystemError();
  ok = ::close(fd) == 0 && ok;
  if (ok && ::rename(temporary.c_str(), path.c_str()) != 0) ok = false;
  if (!ok) {
    const std::string why = cause.empty() ? LastSystemError() : cause;
    std::remove(temporary.c_str());
    throw RuntimeFailure("cannot write " + path.string() + ": " + why);
  }
}

}  // namespace tandem
