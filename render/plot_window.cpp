#include "render/plot_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem::render {

bool IsLongRun(const RunData& run) { return run.steps > kLongRunSteps; }

StepWindow WindowOf(const RunData& run) {
  int centre = -1;
  std::string why;
  if (!run.collisions.empty()) {
    centre = run.collisions.front().step;
    why = "around the first collision";
  } else {
    double smallest = std::numeric_limits<double>::infinity();
    for (const VehicleTrace& t : run.vehicles) {
      for (std::size_t k = 0; k < t.gap_m.size(); ++k) {
        if (std::isfinite(t.gap_m[k]) && t.gap_m[k] < smallest) {
          smallest = t.gap_m[k];
          centre = static_cast<int>(k);
        }
      }
    }
    why = "around the smallest gap";
  }
  StepWindow window;
  if (centre < 0) {
    window = {0, std::min(run.steps, kWindowSteps), "the first steps"};
  } else {
    const int begin = std::clamp(centre - kWindowSteps / 2, 0, std::max(0, run.steps - kWindowSteps));
    window = {begin, std::min(run.steps, begin + kWindowSteps), why};
  }
  return window;
}

Series InWindow(const Series& series, const StepWindow& window, double step_length_s) {
  Series out = series;
  out.x.clear();
  out.y.clear();
  for (std::size_t i = 0; i < series.x.size() && i < series.y.size(); ++i) {
    const int step = static_cast<int>(std::lround(series.x[i] / step_length_s));
    if (!window.Contains(step)) continue;
    out.x.push_back(series.x[i]);
    out.y.push_back(series.y[i]);
  }
  return out;
}

}  // namespace tandem::render
