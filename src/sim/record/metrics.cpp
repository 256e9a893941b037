#include "sim/record/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tandem::sim {

MetricsAccumulator::MetricsAccumulator(const std::vector<Platoon>& platoons, const CostWeights& weights,
                                       double step_length_s)
    : weights_(weights), step_length_s_(step_length_s) {
  for (const Platoon& platoon : platoons) {
    for (std::size_t i = 0; i < platoon.vehicles.size(); ++i) {
      Running running;
      running.metrics.id = platoon.vehicles[i].id;
      running.metrics.is_leader = i == 0;
      running.metrics.min_gap_m = std::numeric_limits<double>::infinity();
      running.predecessor_index = i >= 2 ? static_cast<int>(running_.size()) - 1 : -1;
      running_.push_back(running);
    }
  }
}

void MetricsAccumulator::Add(std::size_t vehicle_index, const StepDeviation& d) {
  Running& r = running_.at(vehicle_index);
  VehicleMetrics& m = r.metrics;
  m.state_cost += weights_.position * d.position_error_m * d.position_error_m +
                  weights_.speed * d.speed_error_mps * d.speed_error_mps;
  m.input_cost += weights_.input * d.input_error_mps2 * d.input_error_mps2;
  if (!m.is_leader) {
    r.sum_sq_spacing += d.position_error_m * d.position_error_m;
    m.max_abs_spacing_error_m = std::max(m.max_abs_spacing_error_m, std::abs(d.position_error_m));
    m.min_gap_m = std::min(m.min_gap_m, d.gap_m);
  }
  r.sum_sq_accel += d.accel_mps2 * d.accel_mps2;
  if (r.samples > 0) {
    const double jerk = (d.accel_mps2 - r.previous_accel) / step_length_s_;
    r.sum_sq_jerk += jerk * jerk;
  }
  r.previous_accel = d.accel_mps2;
  ++r.samples;
}

std::vector<VehicleMetrics> MetricsAccumulator::Finish() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<VehicleMetrics> result;
  for (const Running& r : running_) {
    VehicleMetrics m = r.metrics;
    const double n = static_cast<double>(std::max(r.samples, 1L));
    m.cost = m.state_cost + m.input_cost;
    m.rms_accel_mps2 = std::sqrt(r.sum_sq_accel / n);
    m.rms_jerk_mps3 = r.samples > 1 ? std::sqrt(r.sum_sq_jerk / (n - 1.0)) : 0.0;
    if (m.is_leader) {
      m.rms_spacing_error_m = nan;
      m.max_abs_spacing_error_m = nan;
      m.min_gap_m = nan;
    } else {
      m.rms_spacing_error_m = std::sqrt(r.sum_sq_spacing / n);
    }
    m.spacing_error_amplification = nan;
    if (r.predecessor_index >= 0) {
      const double ahead = running_[static_cast<std::size_t>(r.predecessor_index)].metrics.max_abs_spacing_error_m;
      if (ahead > 0.0) m.spacing_error_amplification = m.max_abs_spacing_error_m / ahead;
    }
    result.push_back(m);
  }
  return result;
}

}  // namespace tandem::sim
