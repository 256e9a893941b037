#pragma once

#include <chrono>
#include <string>

namespace tandem::sim {

// A one-line progress bar on stderr, drawn only when stderr is a terminal and
// the caller enabled it, and at most a few times a second.
class ProgressBar {
 public:
  ProgressBar(std::string label, long total, bool enabled);
  ~ProgressBar();
  void Update(long done);
  // Prints one line of text above the bar (the bar is redrawn under it), or
  // just the line on stderr when no bar is shown.
  void PrintAbove(const std::string& line);

 private:
  void Draw(long done);
  std::string label_;
  long total_;
  long done_{0};
  bool enabled_;
  bool drawn_{false};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace tandem::sim
