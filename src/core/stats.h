#pragma once

#include <vector>

namespace tandem {

// The q-quantile (0 <= q <= 1) of the samples, by linear interpolation
// between order statistics. Returns 0 for no samples.
double Quantile(std::vector<double> samples, double q);
inline double Median(std::vector<double> samples) { return Quantile(std::move(samples), 0.5); }

// Quantiles of many positive timings in fixed memory: a histogram of
// log-spaced bins 1 % wide from 1e-4 to 1e6 (anything outside goes to the
// end bins), so that a long run's timing statistics do not grow with it.
// Quantile is the geometric centre of the bin that holds the q-quantile's
// sample (by rank, as the nearest order statistic): within 0.5 % of it;
// Max is exact.
class TimingSketch {
 public:
  TimingSketch();
  void Add(double value);
  bool empty() const { return count_ == 0; }
  long count() const { return count_; }
  double Quantile(double q) const;
  double Max() const { return max_; }

 private:
  std::vector<long> bins_;
  long count_{0};
  double max_{0.0};
};

}  // namespace tandem
