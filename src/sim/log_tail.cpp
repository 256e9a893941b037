#include "sim/log_tail.h"

#include <fstream>
#include <system_error>

namespace tandem::sim {

std::vector<std::string> LogTail::NewLines(const std::string& prefix) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(file_, error);
  if (error || size <= offset_) return {};  // cheap when nothing was written: one stat
  std::ifstream in(file_, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset_));
  std::string chunk(static_cast<std::size_t>(size - offset_), '\0');
  in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
  chunk.resize(static_cast<std::size_t>(in.gcount()));
  offset_ += chunk.size();
  partial_ += chunk;
  std::vector<std::string> lines;
  std::size_t begin = 0;
  for (std::size_t end = partial_.find('\n'); end != std::string::npos; end = partial_.find('\n', begin)) {
    const std::string line = partial_.substr(begin, end - begin);
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
    begin = end + 1;
  }
  partial_.erase(0, begin);
  return lines;
}

}  // namespace tandem::sim
