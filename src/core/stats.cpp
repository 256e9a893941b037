#include "core/stats.h"

#include <algorithm>
#include <cmath>

namespace tandem {

double Quantile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  std::sort(samples.begin(), samples.end());
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(samples.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, samples.size() - 1);
  const double weight = rank - static_cast<double>(below);
  return samples[below] + weight * (samples[above] - samples[below]);
}

namespace {

constexpr double kSketchLow = 1e-4;
constexpr double kSketchRatio = 1.01;
const double kSketchLogRatio = std::log(kSketchRatio);
constexpr std::size_t kSketchBins = 2316;  // log(1e10) / log(1.01), rounded up

}  // namespace

TimingSketch::TimingSketch() : bins_(kSketchBins, 0) {}

void TimingSketch::Add(double value) {
  const double bin = value > kSketchLow ? std::floor(std::log(value / kSketchLow) / kSketchLogRatio) : 0.0;
  ++bins_[static_cast<std::size_t>(std::min(bin, static_cast<double>(kSketchBins - 1)))];
  max_ = count_ == 0 ? value : std::max(max_, value);
  ++count_;
}

double TimingSketch::Quantile(double q) const {
  if (count_ == 0) return 0.0;
  const long rank = std::lround(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_ - 1));
  long seen = 0;
  for (std::size_t b = 0; b < bins_.size(); ++b) {
    seen += bins_[b];
    if (seen > rank) return std::min(max_, kSketchLow * std::exp((static_cast<double>(b) + 0.5) * kSketchLogRatio));
  }
  return max_;
}

}  // namespace tandem
