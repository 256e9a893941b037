#pragma once

#include <vector>

namespace tandem {

// The q-quantile (0 <= q <= 1) of the samples, by linear interpolation
// between order statistics. Returns 0 for no samples.
double Quantile(std::vector<double> samples, double q);
inline double Median(std::vector<double> samples) { return Quantile(std::move(samples), 0.5); }

}  // namespace tandem
