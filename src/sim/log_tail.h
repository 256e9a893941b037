#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tandem::sim {

// Reads the lines a file gains while another writer appends to it: SUMO's
// log, whose warnings a run relays above its progress bar instead of letting
// SUMO print them into it. Only complete lines are returned; a missing file
// is simply empty.
class LogTail {
 public:
  explicit LogTail(std::filesystem::path file) : file_(std::move(file)) {}
  // The complete lines appended since the last call that start with `prefix`.
  std::vector<std::string> NewLines(const std::string& prefix);

 private:
  std::filesystem::path file_;
  std::uintmax_t offset_{0};
  std::string partial_;
};

}  // namespace tandem::sim
