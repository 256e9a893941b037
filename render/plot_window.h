#pragma once

#include <string>

#include "render/chart.h"
#include "render/run_data.h"

// Long runs (ring.yaml's 2000 steps) drawn whole are a solid band: their
// plots show the whole run decimated, and a window at full resolution.
namespace tandem::render {

constexpr int kWindowSteps = 200;                // the window shown at full resolution
constexpr int kLongRunSteps = 2 * kWindowSteps;  // longer runs are decimated and windowed
constexpr std::size_t kDecimatedPoints =
    80;  // buckets of a whole-run series: long enough to average an oscillation out

struct StepWindow {
  int begin{0};  // steps [begin, end)
  int end{0};
  std::string why;  // for the title: "around the first collision", ...
  bool Contains(int step) const { return step >= begin && step < end; }
};

bool IsLongRun(const RunData& run);
// The window around the first collision, else around the smallest gap,
// else the first kWindowSteps steps.
StepWindow WindowOf(const RunData& run);
// The part of a series whose x (a time in s, at step_length_s per step) lies in the window.
Series InWindow(const Series& series, const StepWindow& window, double step_length_s);

}  // namespace tandem::render
